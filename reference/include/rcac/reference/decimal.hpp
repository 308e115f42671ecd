// Decimal text converted directly into the working precision: constants, table entries, and the
// decimal strings of `rcac eval` requests (engine/src/numeric_io.hpp checks the grammar first).
// A literal like 3.986004418e14 written as a double is rounded to 53 bits before T ever sees it;
// parsing its text keeps the published decimal value to T's precision (correctly rounded for the
// built-in types by strtod/strtold, by Boost's string constructor for multiprecision types).
#pragma once

#include "rcac/reference/scalar.hpp"

#include <cstdlib>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace rcac::reference {

template <class T> T from_decimal(const std::string& text) {
  if constexpr (std::is_floating_point_v<T>) {
    const char* begin = text.c_str();
    char* end = nullptr;
    T v;
    if constexpr (std::is_same_v<T, float>) v = std::strtof(begin, &end);
    else if constexpr (std::is_same_v<T, double>) v = std::strtod(begin, &end);
    else v = std::strtold(begin, &end);
    if (text.empty() || end != begin + text.size())
      throw std::invalid_argument("'" + text + "' is not a decimal number");
    return v;
  } else {
    return T(text);  // Boost.Multiprecision: throws std::runtime_error on malformed text
  }
}

}  // namespace rcac::reference
