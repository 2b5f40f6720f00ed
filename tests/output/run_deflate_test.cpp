// RunDeflater's streams, inflated by zlib: zlib checks the header, the
// codes and the Adler-32 trailer, and the bytes must come back exactly.
#include "core/output/run_deflate.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <random>

namespace {

using openfab::output::RunDeflater;

std::vector<std::uint8_t> inflateAll(const std::vector<std::uint8_t>& stream, std::size_t expected) {
  std::vector<std::uint8_t> out(expected + 16);
  uLongf size = out.size();
  const int rc = ::uncompress(out.data(), &size, stream.data(), stream.size());
  EXPECT_EQ(rc, Z_OK) << "zlib rejected the stream";
  out.resize(rc == Z_OK ? size : 0);
  return out;
}

TEST(RunDeflater, EmptyStreamInflatesToNothing) {
  std::vector<std::uint8_t> stream;
  RunDeflater d(stream);
  d.finish();
  EXPECT_TRUE(inflateAll(stream, 0).empty());
}

TEST(RunDeflater, ZeroRunsOfEveryAwkwardLengthRoundTrip) {
  // Lengths around the 258-byte repeat limit and its 1- and 2-byte tails.
  for (std::size_t run : {1u, 2u, 3u, 4u, 258u, 259u, 260u, 261u, 262u, 516u, 517u, 518u, 519u, 100000u}) {
    std::vector<std::uint8_t> stream, expected{7};
    RunDeflater d(stream);
    d.byte(7);
    d.zeros(run);
    expected.resize(1 + run, 0);
    d.finish();
    EXPECT_EQ(inflateAll(stream, expected.size()), expected) << run;
  }
}

TEST(RunDeflater, MixedBytesAndRunsRoundTripWithTheirChecksum) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<std::uint8_t> stream, expected;
    RunDeflater d(stream);
    const int pieces = 1 + int(rng() % 400);
    for (int i = 0; i < pieces; ++i) {
      if (rng() % 3 == 0) {
        // Long enough, over the whole stream, for Adler-32's sums to wrap.
        const std::size_t n = rng() % (trial % 5 == 0 ? 200000 : 700);
        d.zeros(n);
        expected.resize(expected.size() + n, 0);
      } else {
        const auto v = static_cast<std::uint8_t>(rng() % 4 == 0 ? 0 : rng());
        d.byte(v);
        expected.push_back(v);
      }
    }
    d.finish();
    ASSERT_EQ(inflateAll(stream, expected.size()), expected) << "trial " << trial;
  }
}

TEST(RunDeflater, LongRunsCostAFewBytes) {
  std::vector<std::uint8_t> stream;
  RunDeflater d(stream);
  d.byte(1);
  d.zeros(10'000'000);
  d.finish();
  // 13 bits per 258 bytes: about 63 KB, where stored bytes would be 10 MB.
  EXPECT_LT(stream.size(), 70'000u);
  EXPECT_EQ(inflateAll(stream, 10'000'001).size(), 10'000'001u);
}

TEST(RunDeflater, FewDistinctLiteralsGetShortCodesInEveryBlock) {
  // 200 000 literals from four values: several blocks, each with its own
  // codes: 2 or 3 bits a literal (the end-of-block symbol takes one of
  // the short codes' places), where deflate's fixed codes take 8.
  std::mt19937 rng(2);
  std::vector<std::uint8_t> stream, expected;
  RunDeflater d(stream);
  for (int i = 0; i < 200000; ++i) {
    const auto v = static_cast<std::uint8_t>(1 + rng() % 4);
    d.byte(v);
    expected.push_back(v);
  }
  d.finish();
  EXPECT_LT(stream.size(), 200000u * 5 / 16);  // 2.5 bits
  EXPECT_EQ(inflateAll(stream, expected.size()), expected);
}

}  // namespace
