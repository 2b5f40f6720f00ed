#include "core/common/checksum.h"

#include <gtest/gtest.h>

#include <string_view>

namespace {

TEST(Checksum, MatchesTheStandardCrc32CheckValue) {
  // "123456789" -> 0xcbf43926 is the published CRC-32 check value.
  std::string_view s = "123456789";
  auto crc = openfab::crc32Of({reinterpret_cast<const std::uint8_t*>(s.data()), s.size()});
  EXPECT_EQ(crc, 0xcbf43926u);
  EXPECT_EQ(openfab::crc32Hex(crc), "cbf43926");
}

}  // namespace
