#include "core/output/slot_png.h"

#include <algorithm>
#include <bit>
#include <cstring>
#include <stdexcept>

#include "core/common/checksum.h"
#include "core/output/run_deflate.h"

namespace openfab::output {
namespace {

void appendBigEndian(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) out.push_back(static_cast<std::uint8_t>(v >> shift));
}

void appendChunk(std::vector<std::uint8_t>& png, const char type[4], const std::uint8_t* data, std::size_t size) {
  appendBigEndian(png, static_cast<std::uint32_t>(size));
  const std::size_t typeAt = png.size();
  png.insert(png.end(), type, type + 4);
  png.insert(png.end(), data, data + size);
  appendBigEndian(png, crc32Of({png.data() + typeAt, size + 4}));
}

// End of the run of `row[x]` that starts at x, eight slots at a time.
int runEnd(const std::uint8_t* row, int x, int width) {
  const std::uint64_t pattern = 0x0101010101010101ull * row[x];
  int end = x + 1;
  for (; end + 8 <= width; end += 8) {
    std::uint64_t word;
    std::memcpy(&word, row + end, 8);
    if (const std::uint64_t diff = word ^ pattern) return end + std::countr_zero(diff) / 8;
  }
  while (end < width && row[end] == row[x]) ++end;
  return end;
}

// The zlib stream of the filtered rows: each row is the Sub filter's type
// byte, then per run its first pixel minus the pixel before it (black at
// the row's start) and 3 * (length - 1) zeros.
void deflateRows(const SlotImage& image, std::span<const std::array<std::uint8_t, 3>> palette,
                 std::span<std::int64_t> counts, std::vector<std::uint8_t>& out) {
  constexpr std::uint8_t kSubFilter = 1;
  RunDeflater deflater(out);
  for (int y = 0; y < image.height; ++y) {
    const std::uint8_t* row = image.slots.data() + std::size_t(y) * image.width;
    deflater.byte(kSubFilter);
    std::array<std::uint8_t, 3> before{0, 0, 0};
    for (int x = 0; x < image.width;) {
      const int end = runEnd(row, x, image.width);
      const std::size_t slot = row[x] < palette.size() ? row[x] : 0;
      counts[slot] += end - x;
      const auto& colour = palette[slot];
      for (int c = 0; c < 3; ++c) deflater.byte(static_cast<std::uint8_t>(colour[c] - before[c]));
      deflater.zeros(3 * std::size_t(end - x - 1));
      before = colour;
      x = end;
    }
  }
  deflater.finish();
}

}  // namespace

std::vector<std::uint8_t> encodeSlotPng(const SlotImage& image, std::span<const std::array<std::uint8_t, 3>> palette,
                                        std::span<std::int64_t> counts) {
  if (image.width <= 0 || image.height <= 0 || image.slots.size() != std::size_t(image.width) * image.height)
    throw std::invalid_argument("encodeSlotPng: the slots do not fill a width x height image");
  if (palette.empty() || counts.size() != palette.size())
    throw std::invalid_argument("encodeSlotPng: one count per palette entry is needed");

  std::vector<std::uint8_t> stream;
  stream.reserve(std::size_t(image.height) * 64);
  deflateRows(image, palette, counts, stream);

  static constexpr std::uint8_t kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  std::vector<std::uint8_t> png(kSignature, kSignature + 8);
  png.reserve(stream.size() + 128);
  std::vector<std::uint8_t> header;
  appendBigEndian(header, static_cast<std::uint32_t>(image.width));
  appendBigEndian(header, static_cast<std::uint32_t>(image.height));
  // 8-bit truecolour; deflate, adaptive filtering, no interlace.
  header.insert(header.end(), {8, 2, 0, 0, 0});
  appendChunk(png, "IHDR", header.data(), header.size());
  // IDAT chunks of at most 1 MiB, as libpng writes them in pieces too.
  constexpr std::size_t kChunk = std::size_t(1) << 20;
  for (std::size_t at = 0; at < stream.size(); at += kChunk)
    appendChunk(png, "IDAT", stream.data() + at, std::min(kChunk, stream.size() - at));
  appendChunk(png, "IEND", nullptr, 0);
  return png;
}

}  // namespace openfab::output
