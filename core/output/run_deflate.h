#pragma once
// A zlib stream (RFC 1950/1951) built from bytes and runs of zero bytes,
// for data that is mostly long zero runs: a slice's rows after PNG's Sub
// filter. zlib itself finds those runs by looking at every byte, and then
// sums every byte again for the Adler-32 trailer; here the caller already
// knows the runs, so a run of any length costs a few symbols and one
// multiply-add of the checksum.
//
// The symbols (literals, and repeats of the last byte) are kept for a block
// of up to kBlockSymbols and then written with that block's own Huffman
// codes: a dithered region is literals from a handful of colour
// differences, which deflate's fixed codes would spend 8 or 9 bits on.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace openfab::output {

class RunDeflater {
 public:
  // Appends the stream to `out`.
  explicit RunDeflater(std::vector<std::uint8_t>& out);

  void byte(std::uint8_t value) {
    if (value == 0) {
      ++zeros_;
      return;
    }
    flushZeros();
    push(value);
    a_ += value;
    if (a_ >= kAdlerBase) a_ -= kAdlerBase;
    b_ += a_;
    if (b_ >= kAdlerBase) b_ -= kAdlerBase;
  }
  void zeros(std::size_t count) { zeros_ += count; }

  // Ends the block and appends the Adler-32 of everything written.
  void finish();

 private:
  static constexpr std::uint32_t kAdlerBase = 65521;
  // zlib's default block holds 16 K symbols; runs make ours far longer in
  // bytes, so a few times more symbols per block costs little memory.
  static constexpr std::size_t kBlockSymbols = std::size_t(1) << 16;

  // A symbol: 0..255 a literal, 256 + n a repeat of the last byte n times
  // (3 <= n <= 258).
  void push(std::uint16_t symbol) {
    symbols_.push_back(symbol);
    if (symbols_.size() == kBlockSymbols) writeBlock(false);
  }
  void flushZeros();
  void writeBlock(bool last);
  void put(std::uint32_t bits, int count);

  std::vector<std::uint8_t>& out_;
  std::vector<std::uint16_t> symbols_;
  std::uint64_t bitBuffer_ = 0;
  int bitCount_ = 0;
  std::size_t zeros_ = 0;  // pending zero bytes, not yet encoded
  std::uint32_t a_ = 1, b_ = 0;
};

}  // namespace openfab::output
