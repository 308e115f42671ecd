// Trace tables (docs/TRACE_FORMAT.md), as one include: file I/O (io.hpp), the CSV codec (csv.hpp),
// decimal numbers (decimal.hpp), SHA-256 (sha256.hpp), the comparison of `rcac compare`
// (compare.hpp) and digits of agreement (accuracy.hpp). New code includes what it uses.
#pragma once

#include "rcac/common/accuracy.hpp"
#include "rcac/common/compare.hpp"
#include "rcac/common/csv.hpp"
#include "rcac/common/decimal.hpp"
#include "rcac/common/errors.hpp"
#include "rcac/common/io.hpp"
#include "rcac/common/sha256.hpp"
