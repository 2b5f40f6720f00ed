#pragma once
// The resume journal every streaming exporter keeps in its output folder:
// one durable JSON line per completed slab, written only after the slab's
// files are complete on disk. `--resume` reads it back to find where the
// previous run stopped; a torn last line (crash mid-append) is ignored.
//
// The first line fingerprints the job (printer, sizes, layer range), so a
// journal left by a different print is never trusted.
#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/output/slice_sink.h"

namespace openfab::exporter {

class LayerJournal {
 public:
  // Opens the journal at `path` for the job `info`. With `resume`, the
  // entries of a matching previous run are loaded; otherwise (or if the job
  // differs) the journal restarts empty.
  void open(const std::filesystem::path& path, const output::PrintInfo& info, const std::string& renderKey,
            bool resume);

  // Entries of completed slabs, oldest first; each has at least "lastLayer".
  const std::vector<nlohmann::json>& entries() const { return entries_; }
  // First layer not yet written, or info.firstLayer when nothing was.
  int nextLayer() const { return nextLayer_; }

  // Records a completed slab ending at entry["lastLayer"] durably.
  void append(const nlohmann::json& entry);
  // Drops all but the first `count` entries (their files failed to verify).
  void keepFirst(std::size_t count);
  // The job is complete: the journal is no longer needed.
  void remove();

 private:
  std::filesystem::path path_;
  nlohmann::json fingerprint_;
  int firstLayer_ = 0;
  std::vector<nlohmann::json> entries_;
  int nextLayer_ = 0;
};

// The fingerprint line of a job (exposed for tests).
nlohmann::json jobFingerprint(const output::PrintInfo& info, const std::string& renderKey);

}  // namespace openfab::exporter
