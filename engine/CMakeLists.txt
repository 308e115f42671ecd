# The engine: what every rcac command computes (run, eval, golden, compare, sweep), the registry of
# precisions, the systems' runs and eval components, output files and manifests, the MPI world.
# The command line (cli/), the Python module (python/), the fuzz targets and the tests stand on it
# through its public headers, include/rcac/engine/.
#
# Translation units are split by working precision: every multiprecision instantiation the engine
# needs is in one file per precision (src/precisions/*.cpp), because each takes long to compile;
# the rest of the engine never includes the multiprecision closed-loop bodies.

# The matplotlib script of `rcac compare --plot`, embedded so that the executable stands alone.
set(RCAC_COMPARE_PLOT_FILE ${CMAKE_CURRENT_SOURCE_DIR}/plot/compare_plot.py)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${RCAC_COMPARE_PLOT_FILE})
file(READ ${RCAC_COMPARE_PLOT_FILE} RCAC_COMPARE_PLOT_PY)
configure_file(plot/compare_plot.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/compare_plot.cpp @ONLY)

file(GLOB_RECURSE RCAC_ENGINE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(NOT RCAC_MULTIPRECISION)  # -DRCAC_MULTIPRECISION=OFF: rcac refuses mp50/mp100 (src/precisions.cpp)
  list(FILTER RCAC_ENGINE_SOURCES EXCLUDE REGEX "_mp(50|100)\\.cpp$")
endif()
add_library(rcac_engine STATIC ${RCAC_ENGINE_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/generated/compare_plot.cpp)
target_include_directories(rcac_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                           PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
find_package(Threads REQUIRED)
target_link_libraries(rcac_engine PUBLIC rcac_reference rcac_fast rcac_common Threads::Threads ${CMAKE_DL_LIBS})
rcac_precompile_headers(rcac_engine)

# MPI for `mpirun -n N rcac sweep` (docs/SWEEPS.md): a plugin that rcac dlopens only when an MPI
# launcher started it, so that no other rcac process pays libmpi's start-up. Built when MPI is found
# (scripts/setup.sh installs Debian's OpenMPI); rcac looks for it beside itself or in ../lib/rcac.
set(MPI_CXX_SKIP_MPICXX ON)  # the C API only (the plugin is C++ for the project's one language)
find_package(MPI COMPONENTS CXX QUIET)
set(RCAC_MPI_FOUND ${MPI_CXX_FOUND} PARENT_SCOPE)
if(MPI_CXX_FOUND)
  add_library(rcac_mpi MODULE mpi/rcac_mpi_plugin.cpp)
  target_link_libraries(rcac_mpi PRIVATE MPI::MPI_CXX)
  # Beside the rcac executable (build/cli), where MpiWorld looks first after $RCAC_MPI_PLUGIN.
  set_target_properties(rcac_mpi PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/cli)
  add_dependencies(rcac_engine rcac_mpi)
  install(TARGETS rcac_mpi LIBRARY DESTINATION lib/rcac)  # where an installed bin/rcac looks (../lib/rcac)
  message(STATUS "rcac: MPI found (${MPI_CXX_LIBRARIES}); building the MPI plugin of rcac sweep")
else()
  message(STATUS "rcac: MPI not found; mpirun -n N rcac sweep will refuse to start (install libopenmpi-dev)")
endif()
