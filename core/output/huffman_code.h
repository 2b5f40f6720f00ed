#pragma once
// Length-limited canonical Huffman codes, as deflate's dynamic blocks need
// them (RFC 1951 §3.2.2).
#include <cstdint>
#include <span>
#include <vector>

namespace openfab::output {

// Code lengths (0 for unused symbols) no longer than maxLength. At least
// two symbols get a code, so that every code is complete, even one that
// carries a single symbol. Deterministic: ties go to the lower symbol.
std::vector<std::uint8_t> huffmanLengths(std::span<const std::uint32_t> frequencies, int maxLength);

// Each symbol's canonical code for lengths, bit-reversed: deflate writes
// Huffman codes starting with their most significant bit into a stream
// that is otherwise filled from the least significant bit.
std::vector<std::uint32_t> canonicalCodes(std::span<const std::uint8_t> lengths);

}  // namespace openfab::output
