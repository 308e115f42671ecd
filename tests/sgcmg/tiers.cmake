# System A's unit-test cases that stay out of the quick tier (tests/CMakeLists.txt): each takes seconds.
set(RCAC_NOT_QUICK_test_reference_closed_loop "ReferenceClosedLoop.TheUnfilteredControlTermAsPrintedDivergesTheNominalScenario")
