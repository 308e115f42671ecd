# Every tests/test_*.cpp is one GoogleTest executable; RapidCheck properties run inside GoogleTest.
find_package(GTest REQUIRED)
find_package(rapidcheck REQUIRED)
file(GLOB RCAC_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
include(GoogleTest)
foreach(src ${RCAC_TEST_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/testing/include)
  target_link_libraries(${name} PRIVATE rcac_reference rcac_fast rcac_cli_lib GTest::gtest_main rapidcheck)
  target_compile_definitions(${name} PRIVATE RCAC_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit")
endforeach()
# docs/EQUATIONS.md names existing functions and tests, and maps every equation the code cites.
add_test(NAME docs_equations COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_equations.py ${CMAKE_SOURCE_DIR})
set_tests_properties(docs_equations PROPERTIES LABELS "unit")
# Tests that drive the rcac executable (tests/cli/*.sh).
file(GLOB RCAC_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
foreach(script ${RCAC_CLI_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME cli_${name} COMMAND bash ${script} $<TARGET_FILE:rcac> ${CMAKE_SOURCE_DIR})
  set_tests_properties(cli_${name} PROPERTIES LABELS "cli" SKIP_RETURN_CODE 77)
endforeach()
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
add_test(NAME install_package COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/install_package.sh
         ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR} ${CMAKE_CXX_COMPILER})
set_tests_properties(install_package PROPERTIES LABELS "install" TIMEOUT 600)

# libFuzzer targets of the readers (fuzz/README.md), briefly: 20 s each plus the clang build of
# build-fuzz; skipped (77) without clang-14 and libfuzzer-14-dev. A long run: bash fuzz/run.sh 600.
add_test(NAME fuzz_short COMMAND bash ${CMAKE_SOURCE_DIR}/fuzz/run.sh 20)
set_tests_properties(fuzz_short PROPERTIES LABELS fuzz SKIP_RETURN_CODE 77 TIMEOUT 900)
