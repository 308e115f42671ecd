# Proof checks: executables that verify the paper's claims in high precision and print the digits
# each certifies. ctest label "proof"; run them alone with `ctest --test-dir build -L proof -V`.
foreach(check proof_math proof_dynamics proof_literal_covariance)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${check}.cpp)
    add_executable(${check} ${check}.cpp)
    target_link_libraries(${check} PRIVATE rcac_reference)
    add_test(NAME ${check} COMMAND ${check})
    set_tests_properties(${check} PROPERTIES LABELS "proof" TIMEOUT 900)
  endif()
endforeach()
