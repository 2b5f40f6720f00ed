#include "core/output/run_deflate.h"

#include <algorithm>
#include <array>
#include <cstring>

#include "core/output/huffman_code.h"

namespace openfab::output {
namespace {

// RFC 1951 §3.2.5: lengths 3..258 as symbol 257 + index and extra bits.
struct LengthCode {
  std::uint16_t index = 0;
  std::uint8_t extraBits = 0;
  std::uint8_t extra = 0;
};

constexpr std::array<LengthCode, 259> makeLengthCodes() {
  constexpr int base[29] = {3,  4,  5,  6,  7,  8,  9,  10, 11,  13,  15,  17,  19,  23, 27,
                            31, 35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258};
  constexpr int extra[29] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
  std::array<LengthCode, 259> codes{};
  for (int length = 3; length <= 258; ++length) {
    int i = 28;
    while (base[i] > length) --i;
    codes[length] = {std::uint16_t(i), std::uint8_t(extra[i]), std::uint8_t(length - base[i])};
  }
  return codes;
}

constexpr std::array<LengthCode, 259> kLengthCodes = makeLengthCodes();
constexpr std::size_t kLiteralLengthSymbols = 286;
constexpr std::size_t kDistanceSymbols = 30;
constexpr std::uint16_t kEndOfBlock = 256;

// The code lengths of both alphabets, run-length coded with the code
// length alphabet's symbols 16 (repeat the previous length 3-6 times), 17
// (3-10 zeros) and 18 (11-138 zeros).
struct CodeLengthSymbol {
  std::uint8_t symbol, extraBits, extra;
};

std::vector<CodeLengthSymbol> runLengthCoded(const std::vector<std::uint8_t>& lengths) {
  std::vector<CodeLengthSymbol> out;
  for (std::size_t i = 0; i < lengths.size();) {
    const std::uint8_t l = lengths[i];
    std::size_t run = 1;
    while (i + run < lengths.size() && lengths[i + run] == l) ++run;
    i += run;
    if (l == 0) {
      for (; run >= 11; run -= std::min<std::size_t>(run, 138))
        out.push_back({18, 7, std::uint8_t(std::min<std::size_t>(run, 138) - 11)});
      if (run >= 3) out.push_back({17, 3, std::uint8_t(run - 3)}), run = 0;
    } else {
      out.push_back({l, 0, 0});
      --run;
      for (; run >= 3; run -= std::min<std::size_t>(run, 6))
        out.push_back({16, 2, std::uint8_t(std::min<std::size_t>(run, 6) - 3)});
    }
    for (; run > 0; --run) out.push_back({l, 0, 0});
  }
  return out;
}

// Used length of an alphabet: without its trailing unused symbols, and
// never under `minimum`.
std::size_t usedLength(const std::vector<std::uint8_t>& lengths, std::size_t minimum) {
  std::size_t n = lengths.size();
  while (n > minimum && lengths[n - 1] == 0) --n;
  return n;
}

}  // namespace

RunDeflater::RunDeflater(std::vector<std::uint8_t>& out) : out_(out) {
  // CMF 0x78: deflate with a 32 KiB window; FLG 0x01: fastest level, and
  // the header's check bits (0x7801 is a multiple of 31).
  out_.push_back(0x78);
  out_.push_back(0x01);
  symbols_.reserve(kBlockSymbols);
}

void RunDeflater::put(std::uint32_t bits, int count) {
  bitBuffer_ |= std::uint64_t(bits) << bitCount_;
  bitCount_ += count;
  if (bitCount_ >= 32) {
    const std::size_t at = out_.size();
    out_.resize(at + 4);
    const std::uint32_t word = static_cast<std::uint32_t>(bitBuffer_);
    const std::uint8_t bytes[4] = {std::uint8_t(word), std::uint8_t(word >> 8), std::uint8_t(word >> 16),
                                   std::uint8_t(word >> 24)};
    std::memcpy(out_.data() + at, bytes, 4);
    bitBuffer_ >>= 32;
    bitCount_ -= 32;
  }
}

void RunDeflater::flushZeros() {
  if (zeros_ == 0) return;
  b_ = static_cast<std::uint32_t>((b_ + (zeros_ % kAdlerBase) * std::uint64_t(a_)) % kAdlerBase);
  // The byte before a pending run is never zero (zeros only accumulate),
  // so the run starts with a literal zero that the repeats then copy.
  std::size_t left = zeros_ - 1;
  zeros_ = 0;
  push(0);
  while (left >= 3) {
    // Leave at least 3 for the last repeat rather than a 1- or 2-byte tail.
    std::size_t n = left;
    if (n > 258) n = left - 258 < 3 ? left - 3 : 258;
    push(static_cast<std::uint16_t>(256 + n));
    left -= n;
  }
  for (; left > 0; --left) push(0);
}

void RunDeflater::writeBlock(bool last) {
  std::vector<std::uint32_t> literalCounts(kLiteralLengthSymbols, 0), distanceCounts(kDistanceSymbols, 0);
  for (const std::uint16_t s : symbols_) {
    if (s < 256) {
      ++literalCounts[s];
    } else {
      ++literalCounts[257 + kLengthCodes[s - 256].index];
      ++distanceCounts[0];  // every repeat is at distance 1
    }
  }
  literalCounts[kEndOfBlock] = 1;
  const auto literalLengths = huffmanLengths(literalCounts, 15);
  const auto distanceLengths = huffmanLengths(distanceCounts, 15);
  const auto literalCodes = canonicalCodes(literalLengths);
  const auto distanceCodes = canonicalCodes(distanceLengths);

  const std::size_t literals = usedLength(literalLengths, 257), distances = usedLength(distanceLengths, 1);
  std::vector<std::uint8_t> both(literalLengths.begin(), literalLengths.begin() + literals);
  both.insert(both.end(), distanceLengths.begin(), distanceLengths.begin() + distances);
  const auto coded = runLengthCoded(both);
  std::vector<std::uint32_t> codeLengthCounts(19, 0);
  for (const auto& c : coded) ++codeLengthCounts[c.symbol];
  const auto codeLengthLengths = huffmanLengths(codeLengthCounts, 7);
  const auto codeLengthCodes = canonicalCodes(codeLengthLengths);
  static constexpr int kOrder[19] = {16, 17, 18, 0, 8, 7, 9, 6, 10, 5, 11, 4, 12, 3, 13, 2, 14, 1, 15};
  int codeLengthsSent = 19;
  while (codeLengthsSent > 4 && codeLengthLengths[kOrder[codeLengthsSent - 1]] == 0) --codeLengthsSent;

  put(last ? 1 : 0, 1);
  put(2, 2);  // BTYPE 10: dynamic Huffman codes
  put(std::uint32_t(literals - 257), 5);
  put(std::uint32_t(distances - 1), 5);
  put(std::uint32_t(codeLengthsSent - 4), 4);
  for (int i = 0; i < codeLengthsSent; ++i) put(codeLengthLengths[kOrder[i]], 3);
  for (const auto& c : coded) {
    put(codeLengthCodes[c.symbol], codeLengthLengths[c.symbol]);
    if (c.extraBits) put(c.extra, c.extraBits);
  }

  const std::uint32_t distanceOne = distanceCodes[0];
  const int distanceOneBits = distanceLengths[0];
  for (const std::uint16_t s : symbols_) {
    if (s < 256) {
      put(literalCodes[s], literalLengths[s]);
    } else {
      const LengthCode& l = kLengthCodes[s - 256];
      const std::size_t symbol = 257 + l.index;
      put(literalCodes[symbol] | (std::uint32_t(l.extra) << literalLengths[symbol]), literalLengths[symbol] + l.extraBits);
      put(distanceOne, distanceOneBits);
    }
  }
  put(literalCodes[kEndOfBlock], literalLengths[kEndOfBlock]);
  symbols_.clear();
}

void RunDeflater::finish() {
  flushZeros();
  writeBlock(true);
  while (bitCount_ > 0) {
    out_.push_back(static_cast<std::uint8_t>(bitBuffer_));
    bitBuffer_ >>= 8;
    bitCount_ -= 8;
  }
  bitBuffer_ = 0;
  bitCount_ = 0;
  const std::uint32_t adler = (b_ << 16) | a_;
  for (int shift = 24; shift >= 0; shift -= 8) out_.push_back(static_cast<std::uint8_t>(adler >> shift));
}

}  // namespace openfab::output
