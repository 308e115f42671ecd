// Shared pieces of the typed property tests: the scalar types and tolerances derived from them.
#pragma once

#include <gtest/gtest.h>
#include <rapidcheck.h>

#include "rcac/reference/scalar.hpp"

namespace rcac::testing {

/// The reference path is tested in both of its precisions, one executable each (tests/CMakeLists.txt
/// compiles a typed suite twice): long double by default (the quick tier), 50 digits with
/// RCAC_TEST_MP50 (the multiprecision instantiation is most of the compile time).
#if RCAC_TEST_MP50
using ReferenceScalars = ::testing::Types<mp50>;
#else
using ReferenceScalars = ::testing::Types<long double>;
#endif

/// Test names say the precision: RotationAndPlant/long_double.…, RotationAndPlant/mp50.….
struct ScalarName {
  template <class T> static std::string GetName(int) { return precision_name<T>() == "long-double" ? "long_double" : precision_name<T>(); }
};

/// A bound of `units` ulps of T at magnitude `scale`.
template <class T> T ulps(double units, const T& scale = T(1)) { return T(units) * epsilon<T>() * scale; }

template <class T> double to_double(const T& x) { return static_cast<double>(x); }

}  // namespace rcac::testing
