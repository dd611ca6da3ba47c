// SPDX-License-Identifier: BSD-3-Clause
// The one definition of a decimal number that glidetrack's inputs accept, config files and
// command-line options alike: a YAML 1.2 core-schema decimal,
// [-+]? ( . digits | digits [ . digits? ] ) ( [eE] [-+]? digits )?
// (no hex, no inf/nan spelt out, no surrounding spaces). The numbers glidetrack writes for
// its readers (util/format.h, shortest_decimal) are decimals of this form.
#pragma once

#include <string>

namespace glidetrack {

bool is_decimal_number(const std::string& s);

}  // namespace glidetrack
