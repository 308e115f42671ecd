// Reading whole files and writing them atomically: the only file I/O of the project's outputs.
#pragma once

#include "rcac/common/errors.hpp"

#include <cstddef>
#include <string>

namespace rcac {

/// The largest file read_text_file reads: no input of the project comes near it, and a name such
/// as /dev/zero must end in an error, not in a read without end.
constexpr std::size_t max_input_file_bytes = std::size_t(1) << 30;

/// The whole file as bytes; InputError(field, "cannot read <path>: <reason>"), also for a file
/// longer than max_input_file_bytes.
std::string read_text_file(const std::string& path, const std::string& field);

/// Writes a temporary file in the same directory, then renames it over path, so that readers see
/// the old file or the whole new one. On failure the temporary is removed and
/// InputError("out", "cannot write <path>: <reason>") is thrown.
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace rcac
