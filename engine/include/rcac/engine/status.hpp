// What an rcac command's outcome means to its caller: the exit statuses (docs/CLI.md) and the one
// mapping of exceptions to them, shared by the command line, `eval --lines` and the Python module.
#pragma once

#include "rcac/common/errors.hpp"

#include <string>

namespace rcac::engine {

/// Exit statuses of every rcac command (also in `rcac --help` and docs/CLI.md).
enum ExitStatus : int {
  kExitOk = 0,             ///< success; `compare`: within tolerance; `golden verify`: verified
  kExitBeyondTolerance = 1,///< `compare`: some value beyond tolerance, a missing column or row count mismatch
  kExitBadInput = 2,       ///< bad usage or input (one line `rcac: error: <field>: <reason>` on stderr)
  kExitDiverged = 3,       ///< `run` / `golden generate`: the closed loop diverged (trace kept)
  kExitGoldenFailed = 4,   ///< `golden verify`: checksum, completeness, format or re-simulation failed
  kExitInternal = 5,       ///< an unexpected internal error (a bug: please report it)
};

/// A golden-verification failure: exit status 4, reported like an InputError.
class VerifyError : public InputError {
 public:
  using InputError::InputError;
};

/// An exception as its caller reports it: the exit status and the field and reason of its one line.
struct Failure {
  ExitStatus status = kExitInternal;
  std::string field, reason;
  std::string text() const { return field + ": " + reason; }
};

/// The exception being handled (call it inside a catch block), classified:
/// - VerifyError → 4 (its field and reason);
/// - InputError → 2 (its field and reason);
/// - a JSON value of the wrong type that slipped past a check, or std::invalid_argument → 2, with
///   `untyped_field` as the field ("input" for a command, "request" for a line of `eval --lines`);
/// - std::bad_alloc → 5, "memory: out of memory"; any other exception → 5, "internal: …".
Failure current_failure(const std::string& untyped_field = "input");

}  // namespace rcac::engine
