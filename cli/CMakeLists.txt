# The `rcac` command line: argv parsing, help and printing, one file per command (src/commands/).
# What the commands compute comes from the engine (engine/). main.cpp only calls rcac::cli::main.
find_path(RCAC_CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)

file(GLOB_RECURSE RCAC_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# A library only so that rcac and its MPI twin rcac-mpi (below) share its objects.
add_library(rcac_cli STATIC ${RCAC_CLI_SOURCES})
target_include_directories(rcac_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${RCAC_CLI11_INCLUDE_DIR})
target_link_libraries(rcac_cli PUBLIC rcac_engine)
rcac_precompile_headers_without_multiprecision(rcac_cli <CLI/CLI.hpp>)

add_executable(rcac main.cpp)
target_link_libraries(rcac PRIVATE rcac_cli)
# A lean start-up (docs/SPEED.md, "Whole process"): rcac is linked statically, GeographicLib and ERFA
# included (fast/CMakeLists.txt), unused sections dropped: the dynamic loader and the first touch of
# each shared library cost more than a whole fast run. A static executable cannot dlopen the MPI
# plugin (engine/CMakeLists.txt), so under mpirun it re-executes rcac-mpi, the same command linked
# dynamically.
option(RCAC_LEAN_EXECUTABLE "link rcac statically (fast start-up); rcac-mpi is then its MPI twin" ON)
if(RCAC_SANITIZE)  # the sanitizers' run-times need the dynamic loader
  set(RCAC_LEAN_EXECUTABLE OFF)
endif()
find_file(RCAC_LIBC_ARCHIVE libc.a PATHS /usr/lib/x86_64-linux-gnu /usr/lib64 /usr/lib NO_DEFAULT_PATH)
if(RCAC_LEAN_EXECUTABLE AND RCAC_LIBC_ARCHIVE)
  set_target_properties(rcac PROPERTIES RCAC_LINK_STATIC_DEPENDENCIES ON)
  target_link_options(rcac PRIVATE -static -Wl,--gc-sections -Wl,-O1)
  if(RCAC_MPI_FOUND)
    add_executable(rcac-mpi main.cpp)
    target_link_libraries(rcac-mpi PRIVATE rcac_cli)
    target_compile_definitions(rcac PRIVATE RCAC_MPI_SIBLING="rcac-mpi")
    add_dependencies(rcac rcac-mpi)
    install(TARGETS rcac-mpi RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
elseif(RCAC_LEAN_EXECUTABLE)
  message(STATUS "rcac: no static libc; rcac linked with static libstdc++ only")
  set_target_properties(rcac PROPERTIES RCAC_LINK_STATIC_DEPENDENCIES ON)
  target_link_options(rcac PRIVATE -static-libstdc++ -static-libgcc -Wl,--gc-sections -Wl,-O1)
endif()
