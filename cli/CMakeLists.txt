# The `rcac` command line (issue 4). The logic lives in the static library rcac_cli_lib so that the
# unit tests can link it; main.cpp only calls rcac::cli::main.
#
# Translation units are split by working precision: every multiprecision instantiation the CLI
# needs is in one file per precision (src/precisions/*.cpp), because each takes minutes to compile;
# the rest of the CLI never includes the multiprecision closed-loop bodies.
find_path(RCAC_CLI11_INCLUDE_DIR CLI/CLI.hpp REQUIRED)

# The matplotlib script of `rcac compare --plot`, embedded so that the executable stands alone.
set(RCAC_COMPARE_PLOT_FILE ${CMAKE_CURRENT_SOURCE_DIR}/plot/compare_plot.py)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${RCAC_COMPARE_PLOT_FILE})
file(READ ${RCAC_COMPARE_PLOT_FILE} RCAC_COMPARE_PLOT_PY)
configure_file(plot/compare_plot.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/compare_plot.cpp @ONLY)

file(GLOB_RECURSE RCAC_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(NOT RCAC_MULTIPRECISION)  # -DRCAC_MULTIPRECISION=OFF: rcac refuses mp50/mp100 (src/precisions.cpp)
  list(FILTER RCAC_CLI_SOURCES EXCLUDE REGEX "_mp(50|100)\\.cpp$")
endif()
add_library(rcac_cli_lib STATIC ${RCAC_CLI_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/generated/compare_plot.cpp)
target_include_directories(rcac_cli_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${RCAC_CLI11_INCLUDE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(rcac_cli_lib PUBLIC rcac_reference rcac_fast rcac_common Threads::Threads ${CMAKE_DL_LIBS})
rcac_precompile_headers(rcac_cli_lib)

# MPI for `mpirun -n N rcac sweep` (docs/SWEEPS.md): a plugin that rcac dlopens only when an MPI
# launcher started it, so that no other rcac process pays libmpi's start-up. Built when MPI is found
# (scripts/setup.sh installs Debian's OpenMPI); rcac looks for it beside itself or in ../lib/rcac.
set(MPI_CXX_SKIP_MPICXX ON)  # the C API only (the plugin is C++ for the project's one language)
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND)
  add_library(rcac_mpi MODULE mpi/rcac_mpi_plugin.cpp)
  target_link_libraries(rcac_mpi PRIVATE MPI::MPI_CXX)
  set_target_properties(rcac_mpi PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  add_dependencies(rcac_cli_lib rcac_mpi)
  install(TARGETS rcac_mpi LIBRARY DESTINATION lib/rcac)  # where an installed bin/rcac looks (../lib/rcac)
  message(STATUS "rcac: MPI found (${MPI_CXX_LIBRARIES}); building the MPI plugin of rcac sweep")
else()
  message(STATUS "rcac: MPI not found; mpirun -n N rcac sweep will refuse to start (install libopenmpi-dev)")
endif()

add_executable(rcac main.cpp)
target_link_libraries(rcac PRIVATE rcac_cli_lib)
# A lean start-up (docs/SPEED.md, "Whole process"): rcac is linked statically, GeographicLib and ERFA
# included (fast/CMakeLists.txt), unused sections dropped: the dynamic loader and the first touch of
# each shared library cost more than a whole fast run. A static executable cannot dlopen the MPI
# plugin, so under mpirun it re-executes rcac-mpi, the same command linked dynamically.
option(RCAC_LEAN_EXECUTABLE "link rcac statically (fast start-up); rcac-mpi is then its MPI twin" ON)
if(RCAC_SANITIZE)  # the sanitizers' run-times need the dynamic loader
  set(RCAC_LEAN_EXECUTABLE OFF)
endif()
find_file(RCAC_LIBC_ARCHIVE libc.a PATHS /usr/lib/x86_64-linux-gnu /usr/lib64 /usr/lib NO_DEFAULT_PATH)
if(RCAC_LEAN_EXECUTABLE AND RCAC_LIBC_ARCHIVE)
  set_target_properties(rcac PROPERTIES RCAC_LINK_STATIC_DEPENDENCIES ON)
  target_link_options(rcac PRIVATE -static -Wl,--gc-sections -Wl,-O1)
  if(MPI_CXX_FOUND)
    add_executable(rcac-mpi main.cpp)
    target_link_libraries(rcac-mpi PRIVATE rcac_cli_lib)
    target_compile_definitions(rcac PRIVATE RCAC_MPI_SIBLING="rcac-mpi")
    add_dependencies(rcac rcac-mpi)
    install(TARGETS rcac-mpi RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  endif()
elseif(RCAC_LEAN_EXECUTABLE)
  message(STATUS "rcac: no static libc; rcac linked with static libstdc++ only")
  set_target_properties(rcac PROPERTIES RCAC_LINK_STATIC_DEPENDENCIES ON)
  target_link_options(rcac PRIVATE -static-libstdc++ -static-libgcc -Wl,--gc-sections -Wl,-O1)
endif()
