ftaudit_gtest(core_error_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/core/error_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/core/vector_trig_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/core/spsc_ring_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/core/worker_thread_test.cpp
  LIBS ftaudit_core)
# Reference closed loop (src/): one executable for plant, control, sim and the simulate CLI.
ftaudit_gtest(sim_test
  SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/model/plant_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/control/barrier_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/control/virtual_law_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/control/trigger_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/scenario/scenario_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/sim/simulate_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/solvers/plant_solver_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/solvers/radau5_scalar_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/solvers/sundials_codes_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/observer/piecewise_poly_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/observer/observer_track_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/observer/reference_cache_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/cli/simulate_cli_test.cpp
  LIBS ftaudit_core
  ENV FTAUDIT_SOURCE_DIR=${PROJECT_SOURCE_DIR}
  TIMEOUT 120)
# Outputs a refactoring must not change (tests/answers/output_digests.py): the 18 simulate
# summaries with their trajectories and events, a 1 000-sample sweep; and its mutated twin
# (one run's rtol moved), which the comparison must reject.
add_test(NAME outputs_are_byte_identical_to_the_pinned_digests
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/answers/output_digests.py --ftaudit $<TARGET_FILE:ftaudit> --check)
add_test(NAME outputs_digest_check_rejects_a_perturbed_run
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tests/answers/output_digests.py --ftaudit $<TARGET_FILE:ftaudit> --check --perturb)
set_tests_properties(outputs_digest_check_rejects_a_perturbed_run PROPERTIES WILL_FAIL TRUE)
