# System B's build fragment of the fast path (included by fast/CMakeLists.txt): the libraries its
# field and Earth rotation use, added to RCAC_FAST_SYSTEM_LIBRARIES.
#
# System B's field: IGRF-14 summed by GeographicLib's SphericalHarmonic, Earth rotation by ERFA.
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
# The exported package recreates this target by name (cmake/rcac_attitudeConfig.cmake.in).
set(RCAC_ERFA_TARGET ${RCAC_ERFA_TARGET} PARENT_SCOPE)

get_target_property(rcac_geographiclib_type GeographicLib::GeographicLib TYPE)
if(rcac_geographiclib_type STREQUAL "INTERFACE_LIBRARY")  # our fallback target (Debian 12)
  rcac_prefer_archive(GeographicLib::GeographicLib GeographicLib)
endif()
rcac_prefer_archive(${RCAC_ERFA_TARGET} erfa)

list(APPEND RCAC_FAST_SYSTEM_LIBRARIES GeographicLib::GeographicLib ${RCAC_ERFA_TARGET})
# What the installed package's pkg-config file names for them (cmake/rcac_attitude.pc.in).
list(APPEND RCAC_PC_SYSTEM_REQUIRES erfa)
list(APPEND RCAC_PC_SYSTEM_EXTERNAL_LIBS -lGeographicLib)
