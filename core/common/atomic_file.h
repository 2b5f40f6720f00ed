#pragma once
// Atomic file output: bytes go to a hidden temporary file in the target's
// folder and are renamed over the target only once completely written and
// flushed. A crash, a cancel or a full disk therefore never leaves a file
// under its final name that looks complete.
#include <cstdint>
#include <filesystem>
#include <span>
#include <string_view>

namespace openfab {

// Durable::yes also flushes the data to the device before the rename, which
// protects against power loss at the cost of a disk flush per file; slices
// skip it (a resumed run re-verifies their checksums) and manifests use it.
enum class Durable { no, yes };

// Writes `bytes` to `path` atomically. Throws InputError naming the path on
// any failure (unwritable folder, full disk); the temporary is removed.
void writeFileAtomically(const std::filesystem::path& path, std::span<const std::uint8_t> bytes,
                         Durable durable = Durable::yes);
void writeFileAtomically(const std::filesystem::path& path, std::string_view text, Durable durable = Durable::yes);

// Appends one line (a journal of completed work). A torn last line after a
// crash is tolerated by readers of the journal.
void appendLine(const std::filesystem::path& path, std::string_view line, Durable durable = Durable::yes);

}  // namespace openfab
