// SPDX-License-Identifier: BSD-3-Clause
// The one definition of a decimal number that glidetrack's inputs accept, config files and
// command-line options alike: a YAML 1.2 core-schema decimal,
// [-+]? ( . digits | digits [ . digits? ] ) ( [eE] [-+]? digits )?
// (no hex, no inf/nan spelt out, no surrounding spaces).
#pragma once

#include <string>

namespace glidetrack {

bool is_decimal_number(const std::string& s);

/// The shortest decimal that reads back to exactly v ("0.1", "1e-06", "0.3490658503988659"), a
/// whole number below 1e7 without an exponent ("700"); "nan", "inf" or "-inf" for a non-finite v.
std::string shortest_decimal(double v);

}  // namespace glidetrack
