# System A's proof checks: what proofs_checks/CMakeLists.txt does beyond one run of each.
# proof_structured_rls computes in long double only, so it builds without multiprecision; it is the
# fast path's structured RLS, at the fast path's optimization level.
list(APPEND RCAC_PROOFS_WITHOUT_MULTIPRECISION proof_structured_rls)
set(RCAC_PROOF_COMPILE_OPTIONS_proof_structured_rls -O2)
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
