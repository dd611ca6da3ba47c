// SPDX-License-Identifier: BSD-3-Clause
// The one number formatter of util/format.h: each form prints a finite number as printf does,
// at any magnitude; NaN reads "n/a" in a table and "nan" in a message, infinities "inf" and
// "-inf" everywhere; the shortest decimal reads back to the same double.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string>

#include "glidetrack/util/format.h"

using namespace glidetrack;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMax = std::numeric_limits<double>::max();
constexpr double kMinNormal = std::numeric_limits<double>::min();
constexpr double kTiniest = std::numeric_limits<double>::denorm_min();

}  // namespace

TEST(Format, FixedPrintsTheGivenDecimalsAsPrintfDoes) {
  // Given finite values of a table, when printed with fixed decimals, then they read as "%.*f".
  EXPECT_EQ(fixed(0.012345, 4), "0.0123");
  EXPECT_EQ(fixed(2.5, 3), "2.500");
  EXPECT_EQ(fixed(12.5, 0), "12");  // round half to even, as printf
  EXPECT_EQ(fixed(-1.25, 1), "-1.2");
  EXPECT_EQ(fixed(100.0 * 0.5, 1), "50.0");
  EXPECT_EQ(fixed(1.0 / 3.0, 17), "0.33333333333333331");
}

TEST(Format, SignedFixedAlwaysShowsTheSign) {
  EXPECT_EQ(signed_fixed(0.25, 2), "+0.25");
  EXPECT_EQ(signed_fixed(-1.5, 2), "-1.50");
  EXPECT_EQ(signed_fixed(0.0, 2), "+0.00");
  EXPECT_EQ(signed_fixed(-0.0, 2), "-0.00");
}

TEST(Format, SignificantPrintsTheGivenDigitsAsPrintfDoes) {
  // Given finite values of a report, when printed to significant digits, then they read as "%.*g".
  EXPECT_EQ(significant(0.012345, 3), "0.0123");
  EXPECT_EQ(significant(0.5, 6), "0.5");
  EXPECT_EQ(significant(1234.5, 3), "1.23e+03");
  EXPECT_EQ(significant(123456789.0, 9), "123456789");
  EXPECT_EQ(significant(1e8, 6), "1e+08");
  EXPECT_EQ(significant(0.1, 17), "0.10000000000000001");
  EXPECT_EQ(significant(1e-5, 6), "1e-05");
}

TEST(Format, ShortestDecimalReadsBackExactly) {
  // Given values of every scale, when printed shortest, then the text is the fewest digits
  // that strtod reads back to the same double, and whole numbers below 1e7 have no exponent.
  EXPECT_EQ(shortest_decimal(0.1), "0.1");
  EXPECT_EQ(shortest_decimal(1e-6), "1e-06");
  EXPECT_EQ(shortest_decimal(700.0), "700");
  EXPECT_EQ(shortest_decimal(100000.0), "100000");
  EXPECT_EQ(shortest_decimal(1e7), "1e+07");
  EXPECT_EQ(shortest_decimal(0.3490658503988659), "0.3490658503988659");
  EXPECT_EQ(shortest_decimal(-2.5), "-2.5");
  for (double v : {0.1, 1.0 / 3.0, 2.0 / 3.0, 1e-300, 6.02214076e23, -123.456, kMax, -kMax, kMinNormal, kTiniest})
    EXPECT_EQ(std::strtod(shortest_decimal(v).c_str(), nullptr), v) << shortest_decimal(v);
}

TEST(Format, NaNIsNotAvailableInATableAndNanInAMessage) {
  // Given a NaN, when printed in a table, then it reads "n/a"; in a message, "nan"; never "-nan".
  const double negative_nan = -kNaN;
  ASSERT_TRUE(std::signbit(negative_nan));
  for (double nan : {kNaN, negative_nan}) {
    EXPECT_EQ(fixed(nan, 4), "n/a");
    EXPECT_EQ(signed_fixed(nan, 2), "n/a");
    EXPECT_EQ(significant(nan, 6), "n/a");
    EXPECT_EQ(fixed(nan, 4, kInMessage), "nan");
    EXPECT_EQ(signed_fixed(nan, 2, kInMessage), "nan");
    EXPECT_EQ(significant(nan, 6, kInMessage), "nan");
    EXPECT_EQ(shortest_decimal(nan), "nan");
    EXPECT_EQ(byte_size(nan), "nan bytes");
  }
}

TEST(Format, InfinitiesReadInfInEveryForm) {
  // Given +inf and -inf, when printed in any form and place, then they read "inf" and "-inf".
  for (PrintedIn where : {kInTable, kInMessage}) {
    EXPECT_EQ(fixed(kInf, 4, where), "inf");
    EXPECT_EQ(fixed(-kInf, 4, where), "-inf");
    EXPECT_EQ(signed_fixed(kInf, 2, where), "inf");
    EXPECT_EQ(signed_fixed(-kInf, 2, where), "-inf");
    EXPECT_EQ(significant(kInf, 6, where), "inf");
    EXPECT_EQ(significant(-kInf, 6, where), "-inf");
  }
  EXPECT_EQ(shortest_decimal(kInf), "inf");
  EXPECT_EQ(shortest_decimal(-kInf), "-inf");
  EXPECT_EQ(byte_size(kInf), "inf bytes");
}

TEST(Format, NegativeZeroKeepsItsSign) {
  // Given -0.0, or a negative value that rounds to zero, when printed, then the sign stays, as printf prints it.
  EXPECT_EQ(fixed(-0.0, 4), "-0.0000");
  EXPECT_EQ(fixed(-1e-9, 4), "-0.0000");
  EXPECT_EQ(fixed(0.0, 4), "0.0000");
  EXPECT_EQ(significant(-0.0, 6), "-0");
  EXPECT_EQ(shortest_decimal(-0.0), "-0");
  EXPECT_EQ(shortest_decimal(0.0), "0");
}

TEST(Format, TheLargestAndSmallestDoublesPrintWhole) {
  // Given the extremes of the double, when printed, then no digit is cut off.
  const std::string max_fixed = fixed(kMax, 2);
  EXPECT_EQ(max_fixed.size(), 309u + 3u);
  EXPECT_EQ(max_fixed.substr(0, 17), "17976931348623157");
  EXPECT_EQ(max_fixed.substr(max_fixed.size() - 3), ".00");
  EXPECT_EQ(fixed(-kMax, 0).size(), 310u);
  EXPECT_EQ(fixed(-kMax, 0)[0], '-');
  EXPECT_EQ(significant(kMax, 17), "1.7976931348623157e+308");
  EXPECT_EQ(significant(-kMax, 6), "-1.79769e+308");
  EXPECT_EQ(shortest_decimal(kMax), "1.7976931348623157e+308");
  EXPECT_EQ(shortest_decimal(-kMax), "-1.7976931348623157e+308");
  EXPECT_EQ(significant(kMinNormal, 17), "2.2250738585072014e-308");
  EXPECT_EQ(shortest_decimal(kMinNormal), "2.2250738585072014e-308");
  EXPECT_EQ(significant(kTiniest, 3), "4.94e-324");
  EXPECT_EQ(shortest_decimal(kTiniest), "5e-324");
  EXPECT_EQ(fixed(kTiniest, 4), "0.0000");
  EXPECT_EQ(fixed(kMinNormal, 17), "0.00000000000000000");
}

TEST(Format, ByteSizesReadInPowersOf1024) {
  EXPECT_EQ(byte_size(0.0), "0 bytes");
  EXPECT_EQ(byte_size(800.0), "800 bytes");
  EXPECT_EQ(byte_size(1023.0), "1023 bytes");
  EXPECT_EQ(byte_size(1024.0), "1.0 KiB");
  EXPECT_EQ(byte_size(1536.0), "1.5 KiB");
  EXPECT_EQ(byte_size(1048576.0), "1.0 MiB");
  EXPECT_EQ(byte_size(4.0 * 1073741824.0), "4.0 GiB");
  EXPECT_EQ(byte_size(std::ldexp(1.0, 60)), "1.0 EiB");
  EXPECT_EQ(byte_size(kMax), "1.56e+290 EiB");
}

TEST(Format, APrecisionOutOfRangeIsRefused) {
  // Given a precision no printf form gives exactly, when asked for, then the call names it.
  EXPECT_THROW(fixed(1.0, -1), std::invalid_argument);
  EXPECT_THROW(fixed(1.0, 18), std::invalid_argument);
  EXPECT_THROW(signed_fixed(1.0, 18), std::invalid_argument);
  EXPECT_THROW(significant(1.0, 0), std::invalid_argument);
  EXPECT_THROW(significant(1.0, 18), std::invalid_argument);
  EXPECT_EQ(fixed(1.0, 17), "1.00000000000000000");
  EXPECT_EQ(significant(1.0, 1), "1");
}
