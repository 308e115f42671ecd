// Reading whole files and writing them atomically: the only file I/O of the project's outputs.
#pragma once

#include "rcac/common/errors.hpp"

#include <string>

namespace rcac {

/// The whole file as bytes; InputError(field, "cannot read <path>: <reason>").
std::string read_text_file(const std::string& path, const std::string& field);

/// Writes a temporary file in the same directory, then renames it over path, so that readers see
/// the old file or the whole new one. On failure the temporary is removed and
/// InputError("out", "cannot write <path>: <reason>") is thrown.
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace rcac
