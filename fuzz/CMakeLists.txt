# libFuzzer targets of the readers (fuzz/README.md). A project of its own, configured apart from the
# main build with clang:  CC=clang-14 CXX=clang++-14 cmake -S fuzz -B build-fuzz
# It compiles only the precision-independent sources it needs (common, scenario) straight from the
# main tree, instrumented; nothing of the multiprecision reference or of cli/ is built here.
cmake_minimum_required(VERSION 3.20)
project(rcac_fuzz LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "fuzz/ needs clang (libFuzzer): CC=clang-14 CXX=clang++-14 cmake -S fuzz -B build-fuzz")
endif()

get_filename_component(RCAC_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/.. ABSOLUTE)
file(READ ${RCAC_ROOT}/CMakeLists.txt RCAC_TOP)
string(REGEX MATCH "project\\(rcac_attitude VERSION ([0-9.]+)" _ "${RCAC_TOP}")
set(RCAC_VERSION_STRING ${CMAKE_MATCH_1})

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)

set(RCAC_SAN -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g -O1)

# common and scenario, as rcac_common and rcac_scenario of the top-level CMakeLists.txt (globs alike).
file(GLOB RCAC_FUZZ_LIB_SOURCES CONFIGURE_DEPENDS ${RCAC_ROOT}/common/src/*.cpp ${RCAC_ROOT}/scenario/src/*.cpp
     ${RCAC_ROOT}/scenario/src/systems/*.cpp)
add_library(rcac_fuzz_lib STATIC ${RCAC_FUZZ_LIB_SOURCES})
target_include_directories(rcac_fuzz_lib PUBLIC ${RCAC_ROOT}/common/include ${RCAC_ROOT}/scenario/include)
target_link_libraries(rcac_fuzz_lib PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)
target_compile_definitions(rcac_fuzz_lib PUBLIC RCAC_VERSION="${RCAC_VERSION_STRING}")
target_compile_options(rcac_fuzz_lib PUBLIC ${RCAC_SAN} -fsanitize=fuzzer-no-link)
target_link_options(rcac_fuzz_lib PUBLIC -fsanitize=address,undefined)

foreach(t fuzz_scenario_json fuzz_trace_csv fuzz_theta_csv)
  add_executable(${t} ${t}.cpp)
  target_link_libraries(${t} PRIVATE rcac_fuzz_lib)
  target_compile_options(${t} PRIVATE -fsanitize=fuzzer)
  target_link_options(${t} PRIVATE -fsanitize=fuzzer)
endforeach()
