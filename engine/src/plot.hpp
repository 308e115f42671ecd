// Figures drawn by Debian's python3 and matplotlib from data the CLI computes (`rcac compare --plot`).
#pragma once

#include "rcac/common/compare.hpp"

#include <string>

namespace rcac::engine {

/// Checks an output name for a figure before any work: it ends in .png or .svg (InputError "plot").
void check_plot_path(const std::string& out);

/// Draws the digits of agreement of each family against time into out (.png or .svg), written
/// completely or not at all. InputError("plot", …) if python3 or matplotlib is missing or fails.
void plot_digits_against_time(const DigitsAgainstTime& d, const std::string& out, const std::string& title, double rtol);

}  // namespace rcac::engine
