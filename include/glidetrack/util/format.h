// SPDX-License-Identifier: BSD-3-Clause
// The one number formatter: the forms in which glidetrack prints numbers in tables, reports,
// messages and text files, and one policy for values that are not finite. (CSV logs and JSON
// files have exact forms of their own, io/csv_log.h and io/json.h.)
//
//   fixed(0.012345, 4)          "0.0123"     tables: a fixed number of decimals, "%.*f"
//   signed_fixed(0.25, 2)       "+0.25"      changes and correlations, sign always shown, "%+.*f"
//   significant(0.012345, 3)    "0.0123"     reports and messages: significant digits, "%.*g"
//   shortest_decimal(0.1)       "0.1"        the shortest decimal that reads back to exactly v
//   byte_size(1536.0)           "1.5 KiB"    sizes of files and logs
//
// One policy for values that are not finite:
//   - +inf and -inf print "inf" and "-inf", in every form.
//   - NaN prints "n/a" in tables and reports (kInTable, the default): there it marks
//     a value that does not exist, such as the error of a trial that stopped before its first
//     sample, or a ratio without a baseline.
//   - NaN prints "nan" in messages and data files (kInMessage, and shortest_decimal always):
//     a message names the value it got, and a NaN that reached a check is a NaN, not a
//     missing entry.
//   - Never "-nan": the sign of a NaN carries no meaning.
// Finite values print exactly as printf prints them, -0.0 and values that round to zero
// included ("-0.0000", "-0"), at any magnitude: fixed(1e308, 0) has all 309 digits.
//
// Util is below every layer, so the model's messages use these forms too; the decimals that
// shortest_decimal writes are the ones the readers accept (io/decimal.h).
#pragma once

#include <string>

namespace glidetrack {

/// Where a number is printed: it decides only how a NaN reads (the policy above).
enum PrintedIn {
  kInTable,    ///< a table, a report or a progress line: NaN is "n/a"
  kInMessage,  ///< a message or a data file, which names the value it holds: NaN is "nan"
};

/// v with `decimals` digits after the point, "%.*f": fixed(2.5, 3) is "2.500".
/// std::invalid_argument unless decimals is in [0, 17].
std::string fixed(double v, int decimals, PrintedIn where = kInTable);

/// As fixed(), with the sign always shown, "%+.*f": "+0.25", "-1.50", "+0.00".
std::string signed_fixed(double v, int decimals, PrintedIn where = kInTable);

/// v to `digits` significant digits, trailing zeros dropped, "%.*g": significant(1234.5, 3)
/// is "1.23e+03", significant(0.5, 6) is "0.5". std::invalid_argument unless digits is in [1, 17].
std::string significant(double v, int digits, PrintedIn where = kInTable);

/// The shortest decimal that reads back to exactly v ("0.1", "1e-06", "0.3490658503988659"), a
/// whole number below 1e7 without an exponent ("700"); "nan", "inf" or "-inf" for a non-finite v.
std::string shortest_decimal(double v);

/// A size in bytes in powers of 1024: "800 bytes", "1.5 KiB", "4.0 GiB"; "nan bytes" or
/// "inf bytes" for a non-finite size.
std::string byte_size(double bytes);

}  // namespace glidetrack
