# A user's project: an independent System A plant and performance variable, checked against the
# installed rcac_attitude package (README.md). It must build against the install prefix alone.
cmake_minimum_required(VERSION 3.20)
project(rcac_cpp_crosscheck LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(CROSSCHECK_WRONG_VARIANT
       "Build the independent plant with a deliberate error (sign of the wheel term of B2); the suite must fail" OFF)

find_package(rcac_attitude CONFIG REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(GTest REQUIRED)
find_package(rapidcheck REQUIRED)

# The independent implementation sees no rcac header: Eigen only.
add_library(crosscheck_independent STATIC src/independent.cpp)
target_include_directories(crosscheck_independent PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(crosscheck_independent PUBLIC Eigen3::Eigen)
if(CROSSCHECK_WRONG_VARIANT)
  # Private: only this small translation unit is rebuilt when the option changes.
  target_compile_definitions(crosscheck_independent PRIVATE CROSSCHECK_WRONG_VARIANT=1)
endif()

add_executable(crosscheck_tests test_crosscheck.cpp)
target_link_libraries(crosscheck_tests PRIVATE crosscheck_independent rcac::reference rcac::fast rcac::testing
                                               GTest::gtest_main rapidcheck)

enable_testing()
add_test(NAME crosscheck COMMAND crosscheck_tests)
