#pragma once
// PNG encoding into memory with libpng. Rows are produced on demand by a
// callback so a layer never needs a full-size RGB copy; every PNG writer in
// OpenFab (slice stacks, masks, exports) goes through here.
#include <cstdint>
#include <functional>
#include <vector>

namespace openfab::output {

struct PngFormat {
  int width = 0, height = 0;
  int channels = 3;    // 1 (gray) or 3 (RGB)
  int bitDepth = 8;    // 8; 1 (masks) or 16 (height maps) with channels == 1
  // zlib level: 1 is several times faster than the default 6 and slices
  // are large flat regions that compress well even at 1.
  int compression = 1;
};

// Fills one row (width * channels bytes; 1-bit packed MSB first; 16-bit
// big-endian).
using PngRowSource = std::function<void(int row, std::uint8_t* out)>;

std::vector<std::uint8_t> encodePng(const PngFormat& format, const PngRowSource& rows);

// Largest width or height libpng accepts (PNG limit 2^31 - 1, libpng's
// user limit 1,000,000 by default).
inline constexpr int kMaxPngDimension = 1000000;

}  // namespace openfab::output
