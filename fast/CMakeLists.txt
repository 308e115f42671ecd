# Fast path: double precision, fixed-size Eigen types, no allocation in the hot loops.
# -O3 only; no -march flags, so the library and its results are the same on every x86-64 (and
# other) machine it is built for.
file(GLOB RCAC_FAST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(rcac_fast STATIC ${RCAC_FAST_SOURCES})
target_include_directories(rcac_fast PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# rcac_reference_headers only for construction-time helpers (pyramid geometry of make_cmg_plant,
# rodrigues for the command frame), never in the per-step code.
target_link_libraries(rcac_fast PUBLIC rcac_common Eigen3::Eigen PRIVATE rcac_reference_headers)
target_compile_options(rcac_fast PRIVATE -O3)

# Proof check of the structured (SVD-separated) RLS against the dense (A.30-A.31) in long double.
set(RCAC_STRUCTURED_CHECK ${CMAKE_CURRENT_SOURCE_DIR}/../proofs_checks/structured_rls_check.cpp)
if(EXISTS ${RCAC_STRUCTURED_CHECK})
  add_executable(structured_rls_check ${RCAC_STRUCTURED_CHECK})
  target_link_libraries(structured_rls_check PRIVATE rcac_fast rcac_reference_headers)
  target_compile_options(structured_rls_check PRIVATE -O2)
  # The top level calls enable_testing() after this directory is read; enabling it here as well
  # makes CMake write this directory's CTestTestfile, which the top level's one includes.
  enable_testing()
  add_test(NAME proof_structured_rls COMMAND structured_rls_check)
  set_tests_properties(proof_structured_rls PROPERTIES LABELS "proof")
endif()

# ---- System B field: IGRF-14 via GeographicLib's SphericalHarmonic, Earth rotation via ERFA ----
# GeographicLib: upstream installs ship a CMake config; Debian 12's package ships only a find
# module in a non-default place, so fall back to locating the library and header directly.
find_package(GeographicLib CONFIG QUIET)
if(NOT TARGET GeographicLib::GeographicLib)
  find_library(RCAC_GEOGRAPHICLIB_LIBRARY NAMES GeographicLib REQUIRED)
  find_path(RCAC_GEOGRAPHICLIB_INCLUDE_DIR GeographicLib/SphericalHarmonic.hpp REQUIRED)
  add_library(GeographicLib::GeographicLib INTERFACE IMPORTED)
  set_target_properties(GeographicLib::GeographicLib PROPERTIES
    INTERFACE_LINK_LIBRARIES "${RCAC_GEOGRAPHICLIB_LIBRARY}"
    INTERFACE_INCLUDE_DIRECTORIES "${RCAC_GEOGRAPHICLIB_INCLUDE_DIR}")
endif()
# ERFA: pkg-config module `erfa` (liberfa-dev), else the library and header directly.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(ERFA QUIET IMPORTED_TARGET erfa)
endif()
if(TARGET PkgConfig::ERFA)
  set(RCAC_ERFA_TARGET PkgConfig::ERFA)
else()
  find_library(RCAC_ERFA_LIBRARY NAMES erfa REQUIRED)
  find_path(RCAC_ERFA_INCLUDE_DIR erfa.h REQUIRED)
  add_library(rcac_erfa INTERFACE IMPORTED)
  set_target_properties(rcac_erfa PROPERTIES INTERFACE_LINK_LIBRARIES "${RCAC_ERFA_LIBRARY};m"
                                             INTERFACE_INCLUDE_DIRECTORIES "${RCAC_ERFA_INCLUDE_DIR}")
  set(RCAC_ERFA_TARGET rcac_erfa)
endif()
file(GLOB RCAC_MAGNETIC_FAST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/systems/magnetic/*.cpp)
add_library(rcac_magnetic_fast STATIC ${RCAC_MAGNETIC_FAST_SOURCES})
target_include_directories(rcac_magnetic_fast PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rcac_magnetic_fast PUBLIC rcac_common rcac_igrf_table Eigen3::Eigen
                      PRIVATE GeographicLib::GeographicLib ${RCAC_ERFA_TARGET})
target_compile_options(rcac_magnetic_fast PRIVATE -O3)
