#pragma once
// Where a Studio benchmark's JSON report goes: to `out` (written
// atomically, so a killed run leaves no half report), or to stdout.
#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "core/common/atomic_file.h"

namespace openfab::bench {

inline void writeReport(const nlohmann::json& report, const std::string& out) {
  const std::string text = report.dump(2) + "\n";
  if (out.empty())
    std::fputs(text.c_str(), stdout);
  else
    writeFileAtomically(out, text);
}

}  // namespace openfab::bench
