ftaudit_gtest(core_error_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/core/error_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/core/vector_trig_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/core/spsc_ring_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/core/worker_thread_test.cpp
  LIBS ftaudit_core)
# Reference closed loop (src/): one executable for plant, control, sim and the simulate CLI.
ftaudit_gtest(sim_test
  SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/plant/plant_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/control/barrier_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/control/virtual_law_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/control/trigger_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/sim/scenario_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/sim/simulate_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/sim/plant_solver_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/sim/observer_track_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/sim/radau5_scalar_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/cli/simulate_cli_test.cpp
  LIBS ftaudit_core
  ENV FTAUDIT_SOURCE_DIR=${PROJECT_SOURCE_DIR}
  TIMEOUT 120)
