// The IGRF coefficient table (System B field, docs/MODEL.md §8) as text: the project's copy
// data/magnetic/igrf/igrf14coeffs.txt, embedded at build time, and a parser that keeps every number as
// its decimal text so that each path converts it once, directly into its own scalar type
// (the 50-digit reference then holds the published decimal values, not their double roundings).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace rcac::magnetic {

/// One row of the table: `g` or `h`, degree n, order m, one value per epoch (nT), the secular
/// variation after the last epoch (nT/yr). Numbers as they are printed.
struct IgrfRow {
  char kind = 'g';  ///< 'g' (cos mλ) or 'h' (sin mλ)
  int n = 0;
  int m = 0;
  std::vector<std::string> epoch_values_nT;
  std::string secular_variation_nT_per_yr;
};

struct IgrfTable {
  std::vector<std::string> epochs;  ///< decimal years as printed, e.g. "1900.0", ascending, evenly spaced
  int max_degree = 0;               ///< largest n in the rows (13 for IGRF-14)
  std::vector<IgrfRow> rows;        ///< every (g, n, m) with 0 ≤ m ≤ n and (h, n, m) with m ≥ 1, once each
};

/// The text of data/magnetic/igrf/igrf14coeffs.txt as built into the library.
std::string_view igrf14_text();
/// MD5 of that text, computed by CMake when it embedded the file (provenance check against SOURCE.md).
std::string_view igrf14_md5();

/// Parses the IAGA/NOAA text layout (comment lines `#`, a `c/s deg ord` line, a `g/h n m` header
/// with the epochs and a last `YYYY-YY` secular-variation column, then one row per coefficient).
/// Throws std::runtime_error naming the line when the text is not a complete, consistent table.
IgrfTable parse_igrf_table(std::string_view text);

/// igrf14_text() parsed once.
const IgrfTable& igrf14_table();

}  // namespace rcac::magnetic
