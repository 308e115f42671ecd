# Proof checks (proofs_checks/<system>/proof_*.cpp): executables that verify the papers' claims in
# high precision and print the digits each certifies. ctest label "proof"; run them alone with `ctest --test-dir build -L proof -V`.
# Most compute in mp50; -DRCAC_MULTIPRECISION=OFF builds only those a fragment lists in
# RCAC_PROOFS_WITHOUT_MULTIPRECISION.
# One executable per <system>/proof_*.cpp, named after its file (proof_interval_identities: one per
# system, named proof_interval_identities_<system>; built with the interval precision, RCAC_INTERVAL).
# A system's own proof tests beyond one run of each check, and checks that build without
# multiprecision or with other flags, are in its proofs_checks/<system>/checks.cmake (included
# first: add_test names an executable that is defined below, which CMake resolves later).
set(RCAC_PROOFS_WITHOUT_MULTIPRECISION)
file(GLOB RCAC_PROOF_FRAGMENTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/checks.cmake)
foreach(fragment ${RCAC_PROOF_FRAGMENTS})
  include(${fragment})
endforeach()
file(GLOB RCAC_PROOF_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/proof_*.cpp)
set(RCAC_PROOF_CHECKS)
foreach(src ${RCAC_PROOF_SOURCES})
  get_filename_component(check ${src} NAME_WE)
  if(NOT RCAC_MULTIPRECISION AND NOT check IN_LIST RCAC_PROOFS_WITHOUT_MULTIPRECISION)
    continue()
  endif()
  if(check STREQUAL "proof_interval_identities")  # one per system: <system>/proof_interval_identities.cpp
    get_filename_component(system_dir ${src} DIRECTORY)
    get_filename_component(system ${system_dir} NAME)
    if(RCAC_INTERVAL)
      set(check proof_interval_identities_${system})
      add_executable(${check} ${src})
      target_include_directories(${check} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
      target_link_libraries(${check} PRIVATE rcac_reference rcac_interval)
      add_test(NAME ${check} COMMAND ${check})
      set_tests_properties(${check} PROPERTIES LABELS "proof" TIMEOUT 900)
    endif()
    continue()
  endif()
  list(APPEND RCAC_PROOF_CHECKS ${check})
  add_executable(${check} ${src})
  target_include_directories(${check} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})  # proof_report.hpp
  target_link_libraries(${check} PRIVATE rcac_reference rcac_fast)
  add_test(NAME ${check} COMMAND ${check})
  set_tests_properties(${check} PROPERTIES LABELS "proof" TIMEOUT 900)
  if(DEFINED RCAC_PROOF_COMPILE_OPTIONS_${check})
    target_compile_options(${check} PRIVATE ${RCAC_PROOF_COMPILE_OPTIONS_${check}})
  endif()
endforeach()
# One precompiled header for all the proof checks, made by the first.
list(POP_FRONT RCAC_PROOF_CHECKS pch_owner)
rcac_precompile_headers(${pch_owner})
rcac_share_precompiled_headers(${pch_owner} ${RCAC_PROOF_CHECKS})
