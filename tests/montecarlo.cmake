# Monte Carlo sweeps, falsification: one executable, small sweeps.
ftaudit_gtest(montecarlo_test
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/montecarlo/sweep_test.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/montecarlo/sampler_test.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/montecarlo/pool_test.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/montecarlo/table_test.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/montecarlo/checks_test.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/montecarlo/observer_sweep_test.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/montecarlo/sim_model_test.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/montecarlo/falsify_verdict_test.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/montecarlo/sim_metrics_test.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/montecarlo/row_stream_test.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/core/out_dir_test.cpp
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
  # Output directories that cannot mix runs; bad input refused before any work.
  add_test(NAME montecarlo_cli_outdir_lock_manifest_and_bad_input_refused
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/montecarlo/outdir_test.py $<TARGET_FILE:ftaudit>)
  set_tests_properties(montecarlo_cli_outdir_lock_manifest_and_bad_input_refused PROPERTIES TIMEOUT 120)
  # A sweep stopped by SIGINT/SIGTERM >= 20 times and by SIGKILL >= 20 times, resumed each
  # time, gives the same bytes.
  add_test(NAME montecarlo_cli_sweep_killed_20_times_and_resumed_gives_the_same_bytes
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/montecarlo/resume_test.py $<TARGET_FILE:ftaudit> 20)
  set_tests_properties(montecarlo_cli_sweep_killed_20_times_and_resumed_gives_the_same_bytes PROPERTIES
                       TIMEOUT 180 RUN_SERIAL TRUE)
  # Results that must not look better than they are: merge row checks, empty shards,
  # undefined settling times, falsify's failed evaluations and singular centre.
  add_test(NAME montecarlo_cli_bogus_rows_empty_shards_undefined_settling_and_failed_evaluations_are_reported
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/montecarlo/defects_test.py $<TARGET_FILE:ftaudit>)
  set_tests_properties(montecarlo_cli_bogus_rows_empty_shards_undefined_settling_and_failed_evaluations_are_reported
                       PROPERTIES TIMEOUT 120)
  # 10^8 samples under a 2 GiB address-space limit: rows stream to disk, RSS stays bounded.
  add_test(NAME montecarlo_cli_sweep_of_1e8_samples_streams_in_bounded_memory
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/montecarlo/stream_memory_test.py $<TARGET_FILE:ftaudit>)
  add_test(NAME montecarlo_cli_bounded_memory_check_rejects_a_growing_process
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/montecarlo/stream_memory_test.py $<TARGET_FILE:ftaudit> --twin)
  set_tests_properties(montecarlo_cli_sweep_of_1e8_samples_streams_in_bounded_memory
                       montecarlo_cli_bounded_memory_check_rejects_a_growing_process PROPERTIES TIMEOUT 90 RUN_SERIAL TRUE
                       LABELS rlimit)  # an address-space limit: not under ASan, which reserves terabytes
  set_tests_properties(montecarlo_cli_bounded_memory_check_rejects_a_growing_process PROPERTIES WILL_FAIL TRUE)
endif()
# docs/reliability.md's table (input class -> exit code -> message) comes from runs.
add_test(NAME docs_reliability_table_is_generated
         COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/reliability_table.py --ftaudit $<TARGET_FILE:ftaudit> --check)
add_test(NAME docs_reliability_table_check_rejects_an_input_made_valid
         COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/reliability_table.py --ftaudit $<TARGET_FILE:ftaudit> --check --perturb)
set_tests_properties(docs_reliability_table_check_rejects_an_input_made_valid PROPERTIES WILL_FAIL TRUE)
# A 4-shard sweep array + dependent merge on a real single-node Slurm cluster
# (slurm-wlm, munge: `bash scripts/deps.sh --cluster`); skips outside CI when they are absent.
add_test(NAME cluster_slurm_array_merge_equals_single_run
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster/slurm_test.sh $<TARGET_FILE:ftaudit> ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/cluster_test)
set_tests_properties(cluster_slurm_array_merge_equals_single_run PROPERTIES
                     LABELS cluster TIMEOUT 180 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
# GCC 12 at -O1 (the asan preset) reports -Wmaybe-uninitialized inside libstdc++'s std::regex
# (std::function in the NFA's states): a false positive in the library, not in this test.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/montecarlo/sim_metrics_test.cpp
  PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
# The comparison protocols (montecarlo/compare_cli.cpp, montecarlo/compare_tuned.hpp; docs/baselines.md).
ftaudit_gtest(compare_test
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/montecarlo/compare_cli_test.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/montecarlo/compare_tuned_test.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/montecarlo/compare_sweep_test.cpp
  LIBS ftaudit_montecarlo ftaudit_core
  ENV FTAUDIT_SOURCE_DIR=${PROJECT_SOURCE_DIR}
  TIMEOUT 300)
