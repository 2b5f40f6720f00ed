#include "core/export/accumulating_sink.h"

#include <fstream>

#include "core/common/atomic_file.h"
#include "core/common/checksum.h"
#include "core/common/error.h"

namespace openfab::exporter {

AccumulatingSink::AccumulatingSink(ExportTarget target, std::string name)
    : target_(std::move(target)), name_(std::move(name)) {}

std::filesystem::path AccumulatingSink::stateFile() const { return target_.dir / (".openfab-" + name_ + ".state"); }

void AccumulatingSink::begin(const output::PrintInfo& info) {
  info_ = info;
  createOutputFolder(target_.dir);
  state_.assign(stateSize(info), 0);
  journal_.open(target_.dir / (".openfab-" + name_ + ".journal"), info, target_.renderKey, target_.resume);
  if (journal_.entries().empty()) return;
  // The state file holds the sums up to the journal's last slab; its CRC
  // in the journal line tells a matching file from a newer or torn one.
  std::ifstream in(stateFile(), std::ios::binary);
  std::vector<std::int64_t> saved(state_.size());
  in.read(reinterpret_cast<char*>(saved.data()), std::streamsize(saved.size() * sizeof(std::int64_t)));
  const auto bytes = std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(saved.data()),
                                                   saved.size() * sizeof(std::int64_t));
  if (!in || crc32Hex(crc32Of(bytes)) != journal_.entries().back()["state"].get<std::string>()) {
    journal_.keepFirst(0);  // cannot trust it: start over
    return;
  }
  state_ = std::move(saved);
}

void AccumulatingSink::consume(std::span<const output::Slice> slices) {
  int last = -1;
  for (const auto& s : slices) {
    if (s.layer < journal_.nextLayer()) continue;
    accumulate(s);
    last = s.layer;
  }
  if (last < 0) return;
  const auto bytes = std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(state_.data()),
                                                   state_.size() * sizeof(std::int64_t));
  writeFileAtomically(stateFile(), bytes, Durable::yes);
  journal_.append({{"lastLayer", last}, {"state", crc32Hex(crc32Of(bytes))}});
}

void AccumulatingSink::removeWorkFiles() {
  journal_.remove();
  std::error_code ec;
  std::filesystem::remove(stateFile(), ec);
}

}  // namespace openfab::exporter
