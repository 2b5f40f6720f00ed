#!/usr/bin/env python3
"""Merges the render benchmark's per-run JSON files in FOLDER into one
report, {"runs": [...]}, written to OUT (the runs in file-name order)."""
import json
import os
import sys

folder, out = sys.argv[1], sys.argv[2]
runs = [json.load(open(os.path.join(folder, f))) for f in sorted(os.listdir(folder)) if f.endswith(".json")]
with open(out + ".partial", "w") as f:
    json.dump({"runs": runs}, f, indent=2)
os.replace(out + ".partial", out)
print(json.dumps(runs, indent=1))
