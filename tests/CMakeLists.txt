# Every tests/test_*.cpp and tests/<system>/test_*.cpp is one GoogleTest executable (named after its
# file); RapidCheck properties run inside GoogleTest.
# Labels: "unit" for all of them; "quick" (the edit-compile-test tier, README) for those in double and
# long double, but for the few slow ones named in RCAC_NOT_QUICK.
find_package(GTest REQUIRED)
find_package(rapidcheck REQUIRED)
file(GLOB RCAC_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*/test_*.cpp)
if(NOT RCAC_MULTIPRECISION)
  list(FILTER RCAC_TEST_SOURCES EXCLUDE REGEX "_mp(50|100)\\.cpp$")
endif()
# Typed property suites over the reference scalars: compiled once per precision (property_support.hpp),
# NAME for long double and NAME_mp50 for 50 digits, so that the quick tier does not wait for mp50.
set(RCAC_TYPED_SUITES test_reference_rotation_plant test_reference_performance_rcac)
# RCAC_NOT_QUICK_<test>: GoogleTest filters of a unit test's cases that stay out of the quick tier
# (each takes seconds), set by its system in tests/<system>/tiers.cmake.
file(GLOB RCAC_TEST_TIER_FRAGMENTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/tiers.cmake)
foreach(fragment ${RCAC_TEST_TIER_FRAGMENTS})
  include(${fragment})
endforeach()
include(GoogleTest)
function(rcac_unit_test name src)
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/testing/include ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE rcac_reference rcac_fast rcac_engine GTest::gtest_main rapidcheck)
  target_compile_definitions(${name} PRIVATE RCAC_SOURCE_DIR="${CMAKE_SOURCE_DIR}" ${ARGN})
  get_property(owner GLOBAL PROPERTY RCAC_TEST_PCH_OWNER)
  if(NOT owner)  # the first test precompiles the headers, the others reuse them
    rcac_precompile_headers(${name} <gtest/gtest.h> <rapidcheck.h>)
    set_property(GLOBAL PROPERTY RCAC_TEST_PCH_OWNER ${name})
  else()
    rcac_share_precompiled_headers(${owner} ${name})
  endif()
  if(name MATCHES "_mp(50|100)$")
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit")
    return()
  endif()
  if(DEFINED RCAC_NOT_QUICK_${name})
    string(REPLACE ";" ":" slow "${RCAC_NOT_QUICK_${name}}")
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "-${slow}" TEST_LIST ${name}_QUICK PROPERTIES LABELS "unit")
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_FILTER "${slow}" TEST_LIST ${name}_SLOW PROPERTIES LABELS "unit")
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_LIST ${name}_QUICK PROPERTIES LABELS "unit")
  endif()
  # The discovered names exist only when ctest runs: a ctest include file, read after the
  # discovery's own, adds the label quick to them (PROPERTIES cannot pass a list of labels).
  set(labeler ${CMAKE_CURRENT_BINARY_DIR}/${name}_quick_label.cmake)
  file(WRITE ${labeler} "if(${name}_QUICK)\n  set_tests_properties(\${${name}_QUICK} PROPERTIES LABELS \"unit;quick\")\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${labeler})
endfunction()
foreach(src ${RCAC_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  rcac_unit_test(${name} ${src})
  if(name IN_LIST RCAC_TYPED_SUITES AND RCAC_MULTIPRECISION)
    rcac_unit_test(${name}_mp50 ${src} RCAC_TEST_MP50=1)
  endif()
endforeach()
# docs/EQUATIONS.md names existing functions and tests, and maps every equation the code cites.
add_test(NAME docs_equations COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_equations.py ${CMAKE_SOURCE_DIR})
set_tests_properties(docs_equations PROPERTIES LABELS "unit")
add_test(NAME docs_output_keys COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_output_keys.py $<TARGET_FILE:rcac> ${CMAKE_SOURCE_DIR})
set_tests_properties(docs_output_keys PROPERTIES LABELS "cli")
# The oracles (oracles/README.md) import nothing of the project and name none of its C++ folders.
add_test(NAME oracles_independence COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/oracles/check_independence.py ${CMAKE_SOURCE_DIR})
set_tests_properties(oracles_independence PROPERTIES LABELS "unit;quick")
# Code names a system only in that system's folders and the registration (docs/ARCHITECTURE.md).
add_test(NAME layout_system_homes COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/layout/check_system_homes.py ${CMAKE_SOURCE_DIR})
set_tests_properties(layout_system_homes PROPERTIES LABELS "unit;quick")
add_test(NAME layout_system_homes_self_test COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/layout/test_check_system_homes.py)
set_tests_properties(layout_system_homes_self_test PROPERTIES LABELS "unit;quick")
# Tests that drive the rcac executable (tests/cli/*.sh, and a system's own in tests/cli/<system>/).
file(GLOB RCAC_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/*/*.sh)
foreach(script ${RCAC_CLI_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME cli_${name} COMMAND bash ${script} $<TARGET_FILE:rcac> ${CMAKE_SOURCE_DIR})
  set_tests_properties(cli_${name} PROPERTIES LABELS "cli" SKIP_RETURN_CODE 77)
endforeach()
# The enclosures can fail: a one-character mutation in a throw-away copy, built there. A build of its
# own, like the toolchain tier's, so it runs in that tier (.ci/run); alone with -L mutation.
add_test(NAME mutation_enclosures COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mutation/enclosure_mutation.sh
         $<TARGET_FILE:rcac> ${CMAKE_SOURCE_DIR})
set_tests_properties(mutation_enclosures PROPERTIES LABELS "toolchain;mutation" SKIP_RETURN_CODE 77 TIMEOUT 1800)
# Golden traces: checksums, completeness and a re-simulation of the first samples (default suite);
# the whole trace re-simulated in the golden's own precision (label "long").
file(GLOB RCAC_GOLDEN_MANIFESTS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/golden/*/manifest.json)
foreach(manifest ${RCAC_GOLDEN_MANIFESTS})
  get_filename_component(dir ${manifest} DIRECTORY)
  get_filename_component(name ${dir} NAME)
  add_test(NAME golden_verify_${name} COMMAND rcac golden verify --precision long-double --samples 20 ${dir})
  set_tests_properties(golden_verify_${name} PROPERTIES LABELS "cli")
  add_test(NAME golden_full_resimulation_${name} COMMAND rcac golden verify --samples 100000 ${dir})
  set_tests_properties(golden_full_resimulation_${name} PROPERTIES LABELS "long" TIMEOUT 3600)
endforeach()
# The installed C++ package and the example that builds against it alone (tests/install, label "install").
# The instrumented build (RCAC_SANITIZE) runs the tests above under the sanitizers; the package
# test and the toolchain tests below belong to the main build only.
if(RCAC_SANITIZE)
  return()
endif()
add_test(NAME install_package COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/install_package.sh
         ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR} ${CMAKE_CXX_COMPILER})
set_tests_properties(install_package PROPERTIES LABELS "install" TIMEOUT 600)

# Toolchain tests (docs/TOOLCHAINS.md), label "toolchain": one instrumented clang++-14 build
# (ASan + UBSan + libFuzzer hooks, no multiprecision units) in build/instrumented, made by the
# fixture toolchain_build, then the sanitizer run of the tests, the g++/clang++ bit-for-bit
# comparison, and each libFuzzer target for 20 s (a long run: bash fuzz/run.sh 600). All skip (77)
# without clang-14 and libfuzzer-14-dev.
set(RCAC_INSTRUMENTED_BUILD ${CMAKE_BINARY_DIR}/instrumented)
add_test(NAME toolchain_build COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/toolchains/instrumented_build.sh
         ${CMAKE_SOURCE_DIR} ${RCAC_INSTRUMENTED_BUILD})
set_tests_properties(toolchain_build PROPERTIES FIXTURES_SETUP instrumented TIMEOUT 3600)
add_test(NAME toolchain_sanitize COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/toolchains/sanitize.sh
         ${CMAKE_SOURCE_DIR} ${RCAC_INSTRUMENTED_BUILD})
add_test(NAME toolchain_clang_determinism COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/toolchains/clang_determinism.sh
         $<TARGET_FILE:rcac> ${CMAKE_SOURCE_DIR} ${RCAC_INSTRUMENTED_BUILD})
add_test(NAME fuzz_short COMMAND ${CMAKE_COMMAND} -E env RCAC_FUZZ_BUILD=${RCAC_INSTRUMENTED_BUILD}
         bash ${CMAKE_SOURCE_DIR}/fuzz/run.sh 20)
set_tests_properties(toolchain_build toolchain_sanitize toolchain_clang_determinism fuzz_short PROPERTIES
                     LABELS toolchain SKIP_RETURN_CODE 77)
set_tests_properties(toolchain_sanitize toolchain_clang_determinism fuzz_short PROPERTIES
                     FIXTURES_REQUIRED instrumented TIMEOUT 1800)
set_tests_properties(fuzz_short PROPERTIES LABELS "toolchain;fuzz")
