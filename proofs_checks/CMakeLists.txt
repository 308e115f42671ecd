# Proof checks: executables that verify the paper's claims in high precision and print the digits
# each certifies. ctest label "proof"; run them alone with `ctest --test-dir build -L proof -V`.
foreach(check proof_math proof_dynamics proof_gimbal_servo proof_literal_covariance proof_structured_rls proof_magnetic proof_magnetic_markov)
  add_executable(${check} ${check}.cpp)
  target_link_libraries(${check} PRIVATE rcac_reference rcac_fast)
  add_test(NAME ${check} COMMAND ${check})
  set_tests_properties(${check} PROPERTIES LABELS "proof" TIMEOUT 900)
endforeach()
# The structured RLS is the fast path's code run in long double: the same optimization level as there.
target_compile_options(proof_structured_rls PRIVATE -O2)
