# Fast path: double precision, fixed-size Eigen types, no allocation in the hot loops.
# -O3 only; no -march flags, so the library and its results are the same on every x86-64 (and
# other) machine it is built for. It reuses the reference templates at double wherever its own
# code would not be faster (docs/ARCHITECTURE.md), so it links the reference headers.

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

# An executable with the property RCAC_LINK_STATIC_DEPENDENCIES links the static archives of
# GeographicLib and ERFA instead of the shared libraries (the rcac command: each shared library
# costs start-up time, docs/SPEED.md "Whole process"). Everything else links the shared ones.
function(rcac_prefer_archive target archive_name)
  find_library(RCAC_ARCHIVE_${archive_name} NAMES lib${archive_name}.a)
  if(NOT RCAC_ARCHIVE_${archive_name})
    return()
  endif()
  get_target_property(shared ${target} INTERFACE_LINK_LIBRARIES)
  set(static ${shared})
  list(TRANSFORM static REPLACE "^(.*/)?(lib)?${archive_name}(\\.so[.0-9]*)?$" "${RCAC_ARCHIVE_${archive_name}}")
  if(NOT static STREQUAL shared)
    set_property(TARGET ${target} PROPERTY INTERFACE_LINK_LIBRARIES
                 "$<IF:$<BOOL:$<TARGET_PROPERTY:RCAC_LINK_STATIC_DEPENDENCIES>>,${static},${shared}>")
  endif()
endfunction()
get_target_property(rcac_geographiclib_type GeographicLib::GeographicLib TYPE)
if(rcac_geographiclib_type STREQUAL "INTERFACE_LIBRARY")  # our fallback target (Debian 12)
  rcac_prefer_archive(GeographicLib::GeographicLib GeographicLib)
endif()
rcac_prefer_archive(${RCAC_ERFA_TARGET} erfa)

file(GLOB_RECURSE RCAC_FAST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(rcac_fast STATIC ${RCAC_FAST_SOURCES})
target_include_directories(rcac_fast PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(rcac_fast PUBLIC rcac_reference Eigen3::Eigen
                      PRIVATE GeographicLib::GeographicLib ${RCAC_ERFA_TARGET})
if(NOT RCAC_SANITIZE)  # the instrumented build (docs/TOOLCHAINS.md) keeps its -O1
  target_compile_options(rcac_fast PRIVATE -O3)
endif()
rcac_precompile_headers(rcac_fast)
