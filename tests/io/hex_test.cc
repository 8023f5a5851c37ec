// The fingerprints' text form (io/hex.h): 16 lower-case digits out, exactly 16 hexadecimal digits in.
#include <gtest/gtest.h>

#include "aerobat/io/hex.h"

namespace aerobat::io {
namespace {

TEST(Hex16, WritesSixteenZeroPaddedLowerCaseDigitsAndReadsThemBack) {
  EXPECT_EQ(hex16(0), "0000000000000000");
  EXPECT_EQ(hex16(0xbda9120909adc41bull), "bda9120909adc41b");
  for (std::uint64_t v : {0ull, 1ull, 0xffffffffffffffffull, 0x0123456789abcdefull}) EXPECT_EQ(parse_hex16(hex16(v)), v);
  EXPECT_EQ(parse_hex16("BDA9120909ADC41B"), 0xbda9120909adc41bull);
}

TEST(Hex16, RefusesASignAPrefixAndAnyOtherLength) {
  for (const char* text : {"-123456789abcdef", "0x23456789abcdef", "123456789abcdef", "123456789abcdef01", "", "g000000000000000"}) {
    EXPECT_FALSE(parse_hex16(text).has_value()) << text;
  }
}

}  // namespace
}  // namespace aerobat::io
