# Fast path: double precision, fixed-size Eigen types, no allocation in the hot loops.
# -O3 only; no -march flags, so the library and its results are the same on every x86-64 (and
# other) machine it is built for.
file(GLOB RCAC_FAST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(rcac_fast STATIC ${RCAC_FAST_SOURCES})
target_include_directories(rcac_fast PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# rcac_reference_headers only for construction-time helpers (pyramid geometry of make_cmg_plant,
# rodrigues for the command frame), never in the per-step code.
target_link_libraries(rcac_fast PUBLIC rcac_common Eigen3::Eigen PRIVATE rcac_reference_headers)
target_compile_options(rcac_fast PRIVATE -O3)

# Proof check of the structured (SVD-separated) RLS against the dense (A.30-A.31) in long double.
set(RCAC_STRUCTURED_CHECK ${CMAKE_CURRENT_SOURCE_DIR}/../proofs_checks/structured_rls_check.cpp)
if(EXISTS ${RCAC_STRUCTURED_CHECK})
  add_executable(structured_rls_check ${RCAC_STRUCTURED_CHECK})
  target_link_libraries(structured_rls_check PRIVATE rcac_fast rcac_reference_headers)
  target_compile_options(structured_rls_check PRIVATE -O2)
  # The top level calls enable_testing() after this directory is read; enabling it here as well
  # makes CMake write this directory's CTestTestfile, which the top level's one includes.
  enable_testing()
  add_test(NAME proof_structured_rls COMMAND structured_rls_check)
  set_tests_properties(proof_structured_rls PROPERTIES LABELS "proof")
endif()
