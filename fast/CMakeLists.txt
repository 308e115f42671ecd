# Fast path: double precision, fixed-size Eigen types, no allocation in the hot loops.
# -O3 only; no -march flags, so the library and its results are the same on every x86-64 (and
# other) machine it is built for. It reuses the reference templates at double wherever its own
# code would not be faster (docs/ARCHITECTURE.md), so it links the reference headers.
file(GLOB_RECURSE RCAC_FAST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(rcac_fast STATIC ${RCAC_FAST_SOURCES})
target_include_directories(rcac_fast PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(rcac_fast PUBLIC rcac_reference_headers Eigen3::Eigen)
target_compile_options(rcac_fast PRIVATE -O3)
