// The working precisions of the reference path as an X-macro, for the templates that are compiled
// once per precision: a header declares its heavy templates `extern` for each precision
// (RCAC_FOR_EACH_REFERENCE_SCALAR), and the closed loop of its system, reference/src/systems/<system>/
// closed_loop_<precision>.cpp, defines them, so that no other translation unit instantiates them
// again (each instantiation of Eigen's decompositions at a scalar type costs seconds of compile
// time; docs/BUILD.md).
#pragma once

#include "rcac/reference/scalar.hpp"

#if RCAC_HAVE_MULTIPRECISION
#define RCAC_FOR_EACH_REFERENCE_SCALAR(M) M(double) M(long double) M(::rcac::mp50) M(::rcac::mp100)
#else
#define RCAC_FOR_EACH_REFERENCE_SCALAR(M) M(double) M(long double)
#endif

// The extern declarations hold only where the definitions are linked: RCAC_REFERENCE_EXTERN_TEMPLATES
// is set by the library rcac_reference (CMake, for everything that links it). Code that uses the
// header-only target rcac::reference_headers (or rcac::testing) alone instantiates the templates
// itself.
#if RCAC_REFERENCE_EXTERN_TEMPLATES
#define RCAC_FOR_EACH_EXTERN_REFERENCE_SCALAR(M) RCAC_FOR_EACH_REFERENCE_SCALAR(M)
#else
#define RCAC_FOR_EACH_EXTERN_REFERENCE_SCALAR(M)
#endif
