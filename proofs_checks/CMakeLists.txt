# Proof checks (proofs_checks/<system>/proof_*.cpp): executables that verify the papers' claims in
# high precision and print the digits each certifies. ctest label "proof"; run them alone with `ctest --test-dir build -L proof -V`.
# All but proof_structured_rls (long double) compute in mp50, so -DRCAC_MULTIPRECISION=OFF builds that one only.
# One executable per <system>/proof_*.cpp, named after its file (proof_interval_identities: one per
# system, named proof_interval_identities_<system>; built with the interval precision, RCAC_INTERVAL).
file(GLOB RCAC_PROOF_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/proof_*.cpp)
set(RCAC_PROOF_CHECKS)
foreach(src ${RCAC_PROOF_SOURCES})
  get_filename_component(check ${src} NAME_WE)
  if(NOT RCAC_MULTIPRECISION AND NOT check STREQUAL "proof_structured_rls")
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
endforeach()
# One precompiled header for all the proof checks (their flags are the same).
rcac_precompile_headers(proof_structured_rls)
list(REMOVE_ITEM RCAC_PROOF_CHECKS proof_structured_rls)
rcac_share_precompiled_headers(proof_structured_rls ${RCAC_PROOF_CHECKS})
# The structured RLS is the fast path's code run in long double: the same optimization level as there.
target_compile_options(proof_structured_rls PRIVATE -O2)
if(NOT RCAC_MULTIPRECISION)
  return()
endif()
# A-1's table with its 50-digit literal row too (reporting only; the checks are the default run's).
add_test(NAME proof_literal_covariance_with_mp50_literal COMMAND proof_literal_covariance --with-mp50-literal)
set_tests_properties(proof_literal_covariance_with_mp50_literal PROPERTIES LABELS "long" TIMEOUT 900)
# A-13: the growth rate of a perturbation of the gimbal-lock start (60 s in 50 digits, twice), and the
# two ways the invariance check must fail: a perturbed start and a broken symmetry of the plant or of H.
add_test(NAME proof_gimbal_lock_growth COMMAND proof_gimbal_lock --growth --seconds 60)
add_test(NAME proof_gimbal_lock_fails_perturbed_start
         COMMAND proof_gimbal_lock --expect-violation --seconds 2 --set initial_gimbal_offset_rad=[1e-20,0,0,0])
add_test(NAME proof_gimbal_lock_fails_unequal_spin
         COMMAND proof_gimbal_lock --expect-violation --seconds 2 --set wheels[0].spin_rad_s=601)
add_test(NAME proof_gimbal_lock_fails_asymmetric_H
         COMMAND proof_gimbal_lock --expect-violation --seconds 2
                 --set "H=[[0,1.001,0,-1],[-1,0,1,0],[1,1,1,1],[0,1,0,-1],[-1,0,1,0],[1,1,1,1],[0,0,0,0]]")
set_tests_properties(proof_gimbal_lock_growth proof_gimbal_lock_fails_perturbed_start
                     proof_gimbal_lock_fails_unequal_spin proof_gimbal_lock_fails_asymmetric_H
                     PROPERTIES LABELS "proof" TIMEOUT 900)
