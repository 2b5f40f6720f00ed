#include "core/export/layer_journal.h"

#include <fstream>

#include "core/common/atomic_file.h"
#include "core/common/error.h"

namespace openfab::exporter {

nlohmann::json jobFingerprint(const output::PrintInfo& info, const std::string& renderKey) {
  return {{"key", renderKey},             {"job", info.jobName},         {"printer", info.printer.name},
          {"width", info.width},         {"height", info.height},
          {"layerCount", info.layerCount}, {"firstLayer", info.firstLayer},
          {"lastLayer", info.lastLayer},   {"materials", info.printer.materials.size()}};
}

void LayerJournal::open(const std::filesystem::path& path, const output::PrintInfo& info,
                        const std::string& renderKey, bool resume) {
  path_ = path;
  entries_.clear();
  firstLayer_ = nextLayer_ = info.firstLayer;
  fingerprint_ = jobFingerprint(info, renderKey);
  const nlohmann::json& fingerprint = fingerprint_;
  if (resume) {
    std::ifstream in(path);
    std::string line;
    if (in && std::getline(in, line) &&
        nlohmann::json::parse(line, nullptr, false) == fingerprint) {
      while (std::getline(in, line)) {
        nlohmann::json entry = nlohmann::json::parse(line, nullptr, false);
        if (entry.is_discarded() || !entry.contains("lastLayer")) break;  // torn tail
        entries_.push_back(std::move(entry));
      }
    }
  }
  if (!entries_.empty()) {
    nextLayer_ = entries_.back()["lastLayer"].get<int>() + 1;
    return;
  }
  // Fresh start: the fingerprint line replaces whatever was there.
  writeFileAtomically(path_, fingerprint.dump() + "\n");
}

void LayerJournal::append(const nlohmann::json& entry) {
  appendLine(path_, entry.dump());
  entries_.push_back(entry);
  nextLayer_ = entry["lastLayer"].get<int>() + 1;
}

void LayerJournal::keepFirst(std::size_t count) {
  if (count >= entries_.size()) return;
  entries_.resize(count);
  std::string text = fingerprint_.dump() + "\n";
  for (const auto& e : entries_) text += e.dump() + "\n";
  writeFileAtomically(path_, text);
  nextLayer_ = entries_.empty() ? firstLayer_ : entries_.back()["lastLayer"].get<int>() + 1;
}

void LayerJournal::remove() {
  std::error_code ec;
  std::filesystem::remove(path_, ec);
}

}  // namespace openfab::exporter
