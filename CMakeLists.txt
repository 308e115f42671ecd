cmake_minimum_required(VERSION 3.22)  # gtest_discover_tests(TEST_FILTER)
project(rcac_attitude VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O2")

# Build variants (docs/TOOLCHAINS.md). The default builds everything; the two options below make the
# quick and the instrumented builds of the toolchain tests (tests/toolchains/).
option(RCAC_MULTIPRECISION "build the 50- and 100-digit reference path (mp50, mp100; most of the build time)" ON)
option(RCAC_SANITIZE "instrument everything with AddressSanitizer + UndefinedBehaviorSanitizer (-O1 -g)" OFF)
# OFF builds the libraries and rcac only, without GoogleTest, RapidCheck, Google Benchmark or
# pybind11 (scripts/setup.sh run: README command 1).
option(RCAC_BUILD_TESTS "the tests, proof checks, benchmarks and the Python module" ON)
# The same bits from every compiler (docs/TOOLCHAINS.md): no fused multiply-add contraction. g++ contracts
# a*b+c by default in GNU mode and clang++ within an expression, wherever the target has FMA.
add_compile_options(-ffp-contract=off)
if(RCAC_SANITIZE)
  # -fsanitize=fuzzer-no-link adds libFuzzer's coverage hooks when the build is clang's (fuzz/), so
  # one instrumented build serves the sanitizer tests, the clang++ determinism test and the fuzzers.
  # Line tables only: reports name file and line, and the Eigen-heavy units compile several times
  # faster than with full debug information (-g made 45 MB objects).
  set(RCAC_SANITIZE_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    list(APPEND RCAC_SANITIZE_FLAGS -gline-tables-only -fsanitize=fuzzer-no-link)
  else()
    list(APPEND RCAC_SANITIZE_FLAGS -g1)
  endif()
  add_compile_options(${RCAC_SANITIZE_FLAGS})
  add_link_options(-fsanitize=address,undefined)
  set(CMAKE_CXX_FLAGS_RELEASE "-O1")
endif()

# Precompiled headers: the third-party headers that nearly every translation unit parses (Eigen,
# Boost.Multiprecision, nlohmann-json, the standard library) are parsed once per target instead of
# once per unit. Header parsing was most of the front end's time (docs/BUILD.md). A library
# precompiles its own; the single-unit executables of tests/ and proofs_checks/ share one each
# (rcac_share_precompiled_headers). No code changes: the same headers, included first.
option(RCAC_PRECOMPILED_HEADERS "precompile the third-party headers (faster builds)" ON)
set(RCAC_PRECOMPILED_MULTIPRECISION_HEADERS <boost/multiprecision/cpp_bin_float.hpp> <boost/multiprecision/eigen.hpp>
    <boost/math/constants/constants.hpp>)
set(RCAC_PRECOMPILED_OTHER_HEADERS <nlohmann/json.hpp> <algorithm> <cmath> <deque> <functional> <limits> <map> <memory>
    <optional> <stdexcept> <string> <vector>)
function(rcac_precompile_headers target)  # target [extra headers ...]
  if(RCAC_PRECOMPILED_HEADERS)
    target_precompile_headers(${target} PRIVATE <Eigen/Dense> ${RCAC_PRECOMPILED_MULTIPRECISION_HEADERS}
                              ${RCAC_PRECOMPILED_OTHER_HEADERS} ${ARGN})
  endif()
endfunction()
# The same without Boost.Multiprecision, for a target whose units never include it (the command
# line): a header of 180 MB instead of 315 MB, and the CLI's units build in 51 s of CPU instead of 58 s (docs/BUILD.md).
function(rcac_precompile_headers_without_multiprecision target)  # target [extra headers ...]
  if(RCAC_PRECOMPILED_HEADERS)
    target_precompile_headers(${target} PRIVATE <Eigen/Dense> ${RCAC_PRECOMPILED_OTHER_HEADERS} ${ARGN})
  endif()
endfunction()
# Executables with the same flags: the first one listed precompiles, the others reuse its header.
function(rcac_share_precompiled_headers first)
  if(RCAC_PRECOMPILED_HEADERS)
    foreach(t ${ARGN})
      target_precompile_headers(${t} REUSE_FROM ${first})
    endforeach()
  endif()
endfunction()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# MPFI over MPFR (Debian's libmpfi-dev) for `rcac eval --precision interval`, the certified
# enclosures (docs/CLI.md). Without it rcac is built without that precision and says so when asked.
option(RCAC_INTERVAL "build the certified interval precision of rcac eval (needs libmpfi-dev)" ON)
if(RCAC_INTERVAL)
  find_path(RCAC_MPFI_INCLUDE_DIR mpfi.h)
  find_library(RCAC_MPFI_LIBRARY mpfi)
  find_library(RCAC_MPFR_LIBRARY mpfr)
  find_library(RCAC_GMP_LIBRARY gmp)
  if(RCAC_MPFI_INCLUDE_DIR AND RCAC_MPFI_LIBRARY AND RCAC_MPFR_LIBRARY AND RCAC_GMP_LIBRARY)
    add_library(rcac_interval INTERFACE)
    target_include_directories(rcac_interval INTERFACE ${RCAC_MPFI_INCLUDE_DIR})
    # The static archives in an executable with RCAC_LINK_STATIC_DEPENDENCIES (the rcac command,
    # cli/CMakeLists.txt), the shared libraries elsewhere.
    foreach(lib mpfi mpfr gmp)
      string(TOUPPER ${lib} LIB)
      find_library(RCAC_${LIB}_ARCHIVE NAMES lib${lib}.a)
      if(NOT RCAC_${LIB}_ARCHIVE)
        set(RCAC_${LIB}_ARCHIVE ${RCAC_${LIB}_LIBRARY})
      endif()
      target_link_libraries(rcac_interval INTERFACE
        "$<IF:$<BOOL:$<TARGET_PROPERTY:RCAC_LINK_STATIC_DEPENDENCIES>>,${RCAC_${LIB}_ARCHIVE},${RCAC_${LIB}_LIBRARY}>")
    endforeach()
    target_compile_definitions(rcac_interval INTERFACE RCAC_HAVE_INTERVAL=1)
    message(STATUS "rcac: MPFI found (${RCAC_MPFI_LIBRARY}); building rcac eval --precision interval")
  else()
    message(STATUS "rcac: MPFI not found; rcac eval --precision interval is left out (install libmpfi-dev)")
    set(RCAC_INTERVAL OFF)
  endif()
endif()
if(RCAC_BUILD_TESTS)
  find_package(rapidcheck REQUIRED)  # the public generators (rcac_testing) and the tests
else()
  find_package(rapidcheck QUIET)  # rcac_testing only if it is there
endif()
include(GNUInstallDirs)

# The layers (docs/ARCHITECTURE.md): common → scenario → reference → fast → engine → cli.

# ---- common: precision-independent infrastructure (I/O, CSV, decimals, SHA-256, JSON, accuracy, noise) ----
file(GLOB RCAC_COMMON_SOURCES CONFIGURE_DEPENDS common/src/*.cpp)
add_library(rcac_common STATIC ${RCAC_COMMON_SOURCES})
target_include_directories(rcac_common PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/common/include>
                                              $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(rcac_common PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)
target_compile_definitions(rcac_common PUBLIC RCAC_VERSION="${PROJECT_VERSION}")
target_link_libraries(rcac_common PRIVATE Boost::boost)  # its precompiled headers include Boost's
rcac_precompile_headers(rcac_common)

# ---- scenario: the inputs of a run, a common part plus one part per system (scenario/src/systems) ----
file(GLOB RCAC_SCENARIO_SOURCES CONFIGURE_DEPENDS scenario/src/*.cpp scenario/src/systems/*.cpp)
add_library(rcac_scenario STATIC ${RCAC_SCENARIO_SOURCES})
target_include_directories(rcac_scenario PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/scenario/include>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(rcac_scenario PUBLIC rcac_common PRIVATE Boost::boost)  # (its precompiled headers)
rcac_precompile_headers(rcac_scenario)

# ---- reference path: templates over the scalar type (headers), instantiated once per precision
# in reference/src so that the slow multiprecision instantiation is compiled once. ----
add_library(rcac_reference_headers INTERFACE)
target_include_directories(rcac_reference_headers INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/reference/include>
                                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(rcac_reference_headers INTERFACE rcac_scenario Boost::boost)
file(GLOB_RECURSE RCAC_REFERENCE_SOURCES CONFIGURE_DEPENDS reference/src/*.cpp)
if(RCAC_MULTIPRECISION)
  target_compile_definitions(rcac_reference_headers INTERFACE RCAC_HAVE_MULTIPRECISION=1)
else()
  list(FILTER RCAC_REFERENCE_SOURCES EXCLUDE REGEX "_mp(50|100)\\.cpp$")
endif()
# Each system's build fragment (reference/src/systems/<system>/build.cmake): its data and any
# library of its own, whose sources it lists in RCAC_REFERENCE_OWN_LIBRARY_SOURCES (kept out of
# rcac_reference) and whose name (without rcac_) it adds to RCAC_SYSTEM_LIBRARY_NAMES (installed,
# and linked by the package's users: RCAC_PC_SYSTEM_LIBS). The fast path's fragments add the
# outside libraries (fast/CMakeLists.txt): RCAC_PC_SYSTEM_REQUIRES, RCAC_PC_SYSTEM_EXTERNAL_LIBS.
set(RCAC_REFERENCE_OWN_LIBRARY_SOURCES)
set(RCAC_SYSTEM_LIBRARY_NAMES)
file(GLOB RCAC_REFERENCE_SYSTEM_FRAGMENTS CONFIGURE_DEPENDS reference/src/systems/*/build.cmake)
foreach(fragment ${RCAC_REFERENCE_SYSTEM_FRAGMENTS})
  include(${fragment})
endforeach()
list(REMOVE_ITEM RCAC_REFERENCE_SOURCES ${RCAC_REFERENCE_OWN_LIBRARY_SOURCES})
add_library(rcac_reference STATIC ${RCAC_REFERENCE_SOURCES})
target_link_libraries(rcac_reference PUBLIC rcac_reference_headers)
# What links the library uses its once-per-precision instantiations (rcac/reference/instantiation.hpp).
target_compile_definitions(rcac_reference PUBLIC RCAC_REFERENCE_EXTERN_TEMPLATES=1)
rcac_precompile_headers(rcac_reference)


# ---- fast path (double) ----
add_subdirectory(fast)

# ---- testing: the public RapidCheck generators (header only) ----
set(RCAC_LIBRARY_NAMES common scenario reference_headers ${RCAC_SYSTEM_LIBRARY_NAMES} reference fast)
list(TRANSFORM RCAC_SYSTEM_LIBRARY_NAMES PREPEND -lrcac_ OUTPUT_VARIABLE RCAC_PC_SYSTEM_LIBS)
list(JOIN RCAC_PC_SYSTEM_LIBS " " RCAC_PC_SYSTEM_LIBS)
list(JOIN RCAC_PC_SYSTEM_REQUIRES " " RCAC_PC_SYSTEM_REQUIRES)
list(JOIN RCAC_PC_SYSTEM_EXTERNAL_LIBS " " RCAC_PC_SYSTEM_EXTERNAL_LIBS)
if(TARGET rapidcheck)
  add_library(rcac_testing INTERFACE)
  target_include_directories(rcac_testing INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/testing/include>
                                                    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(rcac_testing INTERFACE rcac_reference_headers rapidcheck)
  list(APPEND RCAC_LIBRARY_NAMES testing)
endif()

# The names a user of the installed package links (cmake/install.cmake), also in this build tree.
foreach(name ${RCAC_LIBRARY_NAMES})
  add_library(rcac::${name} ALIAS rcac_${name})
  set_target_properties(rcac_${name} PROPERTIES EXPORT_NAME ${name})
endforeach()

# ---- the engine (what the commands compute) and the command line (argv, help, printing) ----
add_subdirectory(engine)
add_subdirectory(cli)

# The libraries are position-independent in every build, so that the Python module (a shared object)
# can link them, and so that `setup.sh run` and `setup.sh test` compile them with the same flags.
# -fno-semantic-interposition: -fPIC alone lets the
# compiler assume any exported function may be replaced at load time, so it stops inlining them;
# that made the fast RCAC step 20 % slower (docs/SPEED.md, "Position-independent code"). Nothing
# here is meant to be interposed. (The instrumented build keeps its plain objects.)
if(NOT RCAC_SANITIZE)
  list(TRANSFORM RCAC_SYSTEM_LIBRARY_NAMES PREPEND rcac_ OUTPUT_VARIABLE RCAC_SYSTEM_LIBRARIES)
  set(RCAC_PIC_LIBRARIES rcac_common rcac_scenario rcac_reference ${RCAC_SYSTEM_LIBRARIES} rcac_fast rcac_engine)
  set_target_properties(${RCAC_PIC_LIBRARIES} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  foreach(lib ${RCAC_PIC_LIBRARIES})
    target_compile_options(${lib} PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-fno-semantic-interposition>)
  endforeach()
endif()

# ---- tests, proof checks, benchmarks, the Python package ----
if(RCAC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(proofs_checks)
  if(NOT RCAC_SANITIZE)  # benchmarks of an instrumented build would measure the sanitizers
    add_subdirectory(bench)
  endif()
  if(RCAC_SANITIZE AND CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    add_subdirectory(fuzz)  # the libFuzzer targets (fuzz/README.md)
  endif()
  # the Python package rcac (pybind11; built when python3-dev and pybind11-dev are found)
  add_subdirectory(python)
endif()

# ---- install: headers, static libraries, CMake package rcac_attitude, pkg-config file, rcac ----
include(cmake/install.cmake)
