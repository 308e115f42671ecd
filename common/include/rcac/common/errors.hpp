// The one error type for bad input: it names the field and the reason.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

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

/// Names as the messages list them: "a, b, c".
inline std::string comma_list(const std::vector<std::string>& names) {
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  return list;
}

}  // namespace rcac
