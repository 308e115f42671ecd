# The `rcac` command line (issue 4). The logic lives in the static library rcac_cli_lib so that the
# unit tests can link it; main.cpp only calls rcac::cli::main.
#
# Translation units are split by working precision: every multiprecision instantiation the CLI
# needs is in one file per precision (src/precisions/*.cpp), because each takes minutes to compile;
# the rest of the CLI never includes the multiprecision closed-loop bodies.
find_path(RCAC_CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)

file(GLOB_RECURSE RCAC_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(rcac_cli_lib STATIC ${RCAC_CLI_SOURCES})
target_include_directories(rcac_cli_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${RCAC_CLI11_INCLUDE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(rcac_cli_lib PUBLIC rcac_reference rcac_fast rcac_common Threads::Threads)

add_executable(rcac main.cpp)
target_link_libraries(rcac PRIVATE rcac_cli_lib)
