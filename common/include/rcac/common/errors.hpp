// The error type of bad input (scenario files, --set, requests, traces, output paths), kept apart
// from scenario.hpp so that code reading files or JSON need not include the scenario model.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace rcac {

/// An input error: names the field and the reason (e.g. field "J_B_kgm2", reason "not positive definite").
class InputError : public std::runtime_error {
 public:
  InputError(std::string field, std::string reason)
      : std::runtime_error(field + ": " + reason), field_(std::move(field)), reason_(std::move(reason)) {}
  const std::string& field() const { return field_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string field_, reason_;
};

}  // namespace rcac
