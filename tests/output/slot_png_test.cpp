// Slot slices encoded by encodeSlotPng and decoded by libpng, which checks
// every chunk's CRC and the zlib stream: each pixel must be its slot's
// palette colour, and the counts must be the slots' pixel counts.
#include "core/output/slot_png.h"

#include <gtest/gtest.h>
#include <png.h>

#include <random>

namespace {

using openfab::output::encodeSlotPng;
using Palette = std::vector<std::array<std::uint8_t, 3>>;

struct Decoded {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;
};

Decoded decode(const std::vector<std::uint8_t>& png) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  Decoded d;
  if (!png_image_begin_read_from_memory(&image, png.data(), png.size())) {
    ADD_FAILURE() << "libpng: " << image.message;
    return d;
  }
  EXPECT_EQ(image.format & PNG_FORMAT_FLAG_COLOR, PNG_FORMAT_FLAG_COLOR);
  image.format = PNG_FORMAT_RGB;
  d.width = int(image.width);
  d.height = int(image.height);
  d.rgb.resize(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, d.rgb.data(), 0, nullptr)) ADD_FAILURE() << "libpng: " << image.message;
  return d;
}

void expectRoundTrip(int width, int height, const std::vector<std::uint8_t>& slots, const Palette& palette) {
  std::vector<std::int64_t> counts(palette.size(), 0);
  const auto png = encodeSlotPng({width, height, slots}, palette, counts);
  const Decoded d = decode(png);
  ASSERT_EQ(d.width, width);
  ASSERT_EQ(d.height, height);
  std::vector<std::int64_t> expectedCounts(palette.size(), 0);
  for (std::size_t i = 0; i < slots.size(); ++i) {
    const std::size_t slot = slots[i] < palette.size() ? slots[i] : 0;
    ++expectedCounts[slot];
    for (int c = 0; c < 3; ++c)
      ASSERT_EQ(d.rgb[3 * i + c], palette[slot][c]) << "pixel " << i % width << "," << i / width << " channel " << c;
  }
  EXPECT_EQ(counts, expectedCounts);
}

// Rows of random runs: long ones, single pixels, and slots past the palette.
std::vector<std::uint8_t> randomRuns(int width, int height, int maxRun, int slotRange, std::mt19937& rng) {
  std::vector<std::uint8_t> slots(std::size_t(width) * height);
  for (std::size_t i = 0; i < slots.size();) {
    const std::size_t n = std::min<std::size_t>(1 + rng() % maxRun, slots.size() - i);
    std::fill_n(slots.begin() + i, n, static_cast<std::uint8_t>(rng() % slotRange));
    i += n;
  }
  return slots;
}

// Black (void), colours that share channels (zero differences inside a
// pixel), a duplicate, and bytes whose difference wraps around 256.
const Palette kPalette = {{0, 0, 0}, {255, 255, 255}, {255, 0, 0}, {255, 0, 128}, {1, 1, 1}, {255, 255, 255}, {0, 200, 0}};

TEST(SlotPng, RandomRunsDecodeToTheirPaletteColours) {
  std::mt19937 rng(5);
  for (int width : {1, 2, 7, 8, 9, 31, 300}) {
    for (int maxRun : {1, 5, 40, 2000}) {
      const int height = 1 + int(rng() % 23);
      expectRoundTrip(width, height, randomRuns(width, height, maxRun, 9, rng), kPalette);
    }
  }
}

TEST(SlotPng, AnEmptySliceIsTiny) {
  std::vector<std::uint8_t> slots(3600 * 2400, 0);
  std::vector<std::int64_t> counts(kPalette.size(), 0);
  const auto png = encodeSlotPng({3600, 2400, slots}, kPalette, counts);
  EXPECT_EQ(counts[0], 3600 * 2400);
  EXPECT_LT(png.size(), 200'000u);  // 26 MB of RGB
  expectRoundTrip(3600, 2400, slots, kPalette);
}

TEST(SlotPng, ImagesThatDoNotMatchTheirSlotsAreRefused) {
  std::vector<std::uint8_t> slots(10, 1);
  std::vector<std::int64_t> counts(kPalette.size(), 0);
  EXPECT_THROW(encodeSlotPng({4, 3, slots}, kPalette, counts), std::invalid_argument);
  std::vector<std::int64_t> tooFew(2, 0);
  EXPECT_THROW(encodeSlotPng({5, 2, slots}, kPalette, tooFew), std::invalid_argument);
}

}  // namespace
