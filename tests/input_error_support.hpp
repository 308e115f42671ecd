// The InputError a piece of code throws, for the tests of bad input.
#pragma once

#include "rcac/common/errors.hpp"

#include <gtest/gtest.h>

#include <exception>

namespace rcac::testing {

/// The InputError thrown by f, or a test failure (another exception, or nothing thrown).
template <class F> InputError error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected InputError, got another exception: " << e.what();
    return InputError("<other>", e.what());
  }
  ADD_FAILURE() << "expected InputError, nothing was thrown";
  return InputError("<none>", "");
}

}  // namespace rcac::testing
