#pragma once
// Base of the sinks whose state is a fixed array of sums over all layers:
// the support height map (one value per voxel column) and the voxel counts.
// The state is saved with each slab's journal line, so --resume picks it up
// exactly where the previous run stopped.
#include <vector>

#include "core/export/export_sink.h"
#include "core/export/layer_journal.h"

namespace openfab::exporter {

class AccumulatingSink : public ExportSink {
 public:
  explicit AccumulatingSink(ExportTarget target, std::string name);

  void begin(const output::PrintInfo& info) override;
  int resumeFromLayer() override { return journal_.entries().empty() ? -1 : journal_.nextLayer(); }
  void consume(std::span<const output::Slice> slices) override;

 protected:
  // Sized by stateSize(), filled by accumulate(); saved after every slab.
  std::vector<std::int64_t> state_;
  output::PrintInfo info_;
  ExportTarget target_;
  virtual std::size_t stateSize(const output::PrintInfo& info) const = 0;
  virtual void accumulate(const output::Slice& slice) = 0;
  void removeWorkFiles();

 private:
  std::filesystem::path stateFile() const;
  std::string name_;
  LayerJournal journal_;
};

}  // namespace openfab::exporter
