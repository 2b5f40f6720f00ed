#include "core/output/huffman_code.h"

#include <gtest/gtest.h>

#include <random>

namespace {

using openfab::output::canonicalCodes;
using openfab::output::huffmanLengths;

// Sum of 2^-length over coded symbols, times 2^maxLength: equal to
// 2^maxLength exactly when the code is complete (what inflate requires).
std::uint64_t kraft(const std::vector<std::uint8_t>& lengths, int maxLength) {
  std::uint64_t sum = 0;
  for (const auto l : lengths)
    if (l) sum += std::uint64_t(1) << (maxLength - l);
  return sum;
}

TEST(HuffmanCode, SkewedFrequenciesGetTheOptimalLengths) {
  const std::vector<std::uint32_t> f = {1, 1, 2, 4, 0};
  EXPECT_EQ(huffmanLengths(f, 15), (std::vector<std::uint8_t>{3, 3, 2, 1, 0}));
}

TEST(HuffmanCode, OneUsedSymbolStillMakesACompleteCode) {
  const std::vector<std::uint32_t> f = {0, 0, 9, 0};
  const auto l = huffmanLengths(f, 15);
  EXPECT_EQ(l, (std::vector<std::uint8_t>{1, 0, 1, 0}));
  const std::vector<std::uint32_t> none(19, 0);
  EXPECT_EQ(kraft(huffmanLengths(none, 7), 7), 1u << 7);
}

TEST(HuffmanCode, FibonacciFrequenciesAreHeldToTheLimit) {
  // Unlimited, these would need a 29-bit code.
  std::vector<std::uint32_t> f = {1, 1};
  while (f.size() < 30) f.push_back(f[f.size() - 1] + f[f.size() - 2]);
  for (int limit : {7, 9, 15}) {
    const auto l = huffmanLengths(f, limit);
    EXPECT_LE(*std::max_element(l.begin(), l.end()), limit);
    EXPECT_EQ(kraft(l, limit), std::uint64_t(1) << limit) << limit;
  }
}

TEST(HuffmanCode, RandomAlphabetsGiveCompleteCodesWithinTheLimit) {
  std::mt19937 rng(17);
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<std::uint32_t> f(286);
    for (auto& v : f) v = rng() % 3 == 0 ? 0 : rng() % (1u << (rng() % 20));
    const auto l = huffmanLengths(f, 15);
    EXPECT_LE(*std::max_element(l.begin(), l.end()), 15);
    EXPECT_EQ(kraft(l, 15), 1u << 15);
    for (std::size_t s = 0; s < f.size(); ++s)
      if (f[s] > 0) EXPECT_GT(l[s], 0) << s;
  }
}

TEST(HuffmanCode, CanonicalCodesFollowRfc1951) {
  // RFC 1951 §3.2.2's example: lengths (3, 3, 3, 3, 3, 2, 4, 4) give
  // 010 011 100 101 110 00 1110 1111, written here bit-reversed.
  const std::vector<std::uint8_t> lengths = {3, 3, 3, 3, 3, 2, 4, 4};
  EXPECT_EQ(canonicalCodes(lengths), (std::vector<std::uint32_t>{0b010, 0b110, 0b001, 0b101, 0b011, 0b00, 0b0111, 0b1111}));
}

TEST(HuffmanCode, AlphabetsTooLargeForTheLimitAreRefused) {
  const std::vector<std::uint32_t> f(300, 1);
  EXPECT_THROW(huffmanLengths(f, 8), std::invalid_argument);
}

}  // namespace
