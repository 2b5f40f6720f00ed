#!/usr/bin/env bash
# Runs one GUI test binary on an X server: the caller's (./test wraps CTest
# in xvfb-run) or, when there is none, a private Xvfb. QOpenGLWidget needs a
# real X server; Qt's offscreen platform cannot host it.
set -euo pipefail
if [[ -n "${DISPLAY:-}" ]]; then
  exec "$@"
fi
exec xvfb-run -a -s "-screen 0 1600x1000x24" "$@"
