// SPDX-License-Identifier: MIT
#pragma once

#include <string_view>

namespace rfa
{

/// The whole of `text` as a finite plain decimal: an optional sign, digits with an optional
/// fraction, an optional exponent ("-1.5", "+2", ".5", "1e-3"). Nothing else: no blanks, no hex
/// ("0x10", "0X1p3"), no "inf" or "nan", no empty text, nothing after an embedded NUL, no value
/// beyond the range of a double. strtod takes all of those, which is why every number an
/// operator or a file gives goes through here. False leaves `out` unchanged.
bool parse_decimal(std::string_view text, double &out);

}  // namespace rfa
