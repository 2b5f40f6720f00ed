#pragma once
// A slice's PNG (8-bit RGB), written straight from its rows of palette
// slots. Slices are long runs of one slot; after PNG's Sub filter a run is
// its first pixel's colour difference and then zero bytes, so each run is
// found word by word in the slots and handed to RunDeflater as a run,
// without ever making the RGB row. encodePng (libpng) stays the writer for
// everything else.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace openfab::output {

struct SlotImage {
  int width = 0, height = 0;
  std::span<const std::uint8_t> slots;  // width * height, row by row
};

// `counts` (one per palette entry) gains the number of pixels of each slot;
// slots past the palette are written and counted as slot 0.
std::vector<std::uint8_t> encodeSlotPng(const SlotImage& image, std::span<const std::array<std::uint8_t, 3>> palette,
                                        std::span<std::int64_t> counts);

}  // namespace openfab::output
