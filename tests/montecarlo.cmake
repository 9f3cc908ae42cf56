# Monte Carlo sweeps, falsification: one executable, small sweeps.
ftaudit_gtest(montecarlo_test
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/montecarlo/sweep_test.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/montecarlo/checks_test.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/montecarlo/observer_sweep_test.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/montecarlo/sim_model_test.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/montecarlo/falsify_verdict_test.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/montecarlo/sim_metrics_test.cpp
  LIBS ftaudit_montecarlo ftaudit_core
  ENV FTAUDIT_SOURCE_DIR=${PROJECT_SOURCE_DIR}
  TIMEOUT 120)
target_compile_definitions(montecarlo_test PRIVATE FTAUDIT_SOURCE_DIR_FALLBACK="${PROJECT_SOURCE_DIR}")
# End-to-end: thread-count determinism, shards + merge == whole, replay == row, exit codes.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME montecarlo_cli_sweep_merge_and_replay_reproduce_the_single_run
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/montecarlo/cli_test.py $<TARGET_FILE:ftaudit>)
  set_tests_properties(montecarlo_cli_sweep_merge_and_replay_reproduce_the_single_run PROPERTIES TIMEOUT 120)
endif()
