// Shared pieces of the typed property tests: the scalar types and tolerances derived from them.
#pragma once

#include <gtest/gtest.h>
#include <rapidcheck.h>

#include "rcac/reference/scalar.hpp"

namespace rcac::testing {

/// The reference path is tested in both of its precisions.
#if RCAC_HAVE_MULTIPRECISION
using ReferenceScalars = ::testing::Types<long double, mp50>;
#else
using ReferenceScalars = ::testing::Types<long double>;  // -DRCAC_MULTIPRECISION=OFF
#endif

/// A bound of `units` ulps of T at magnitude `scale`.
template <class T> T ulps(double units, const T& scale = T(1)) { return T(units) * epsilon<T>() * scale; }

template <class T> double to_double(const T& x) { return static_cast<double>(x); }

}  // namespace rcac::testing
