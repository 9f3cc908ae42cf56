# Each area owns one file here (sim.cmake, lemmas.cmake, bounds.cmake,
# montecarlo.cmake, report.cmake) so that areas can grow without touching this
# list. Sources mirror the tree: src/x/foo.hpp <-> tests/x/foo_test.cpp,
# lemmas/x/foo.hpp <-> tests/lemmas/x/foo_test.cpp.
foreach(area sim lemmas bounds montecarlo report)
  include(${CMAKE_CURRENT_SOURCE_DIR}/${area}.cmake OPTIONAL)
endforeach()
# The longest script tests start first (CTest's COST orders a run that has no cost data of its
# own, as a clean clone's first run has not): two jobs then end together instead of one job
# finishing a long test alone. The costs are seconds of a release run on 2 cores, rounded.
foreach(cost_test "docs_tables_hold_the_numbers_the_build_gives=110" "classes_have_at_most_15_data_members=20"
                  "report_check_lock_fails_when_a_claims_rule_is_mutated_on_real_runs=12"
                  "cluster_slurm_array_merge_equals_single_run=25" "docs_tables_check_rejects_a_moved_run=20"
                  "report_generator_judges_every_claim_on_synthetic_outputs=16"
                  "montecarlo_cli_bounded_memory_check_rejects_a_growing_process=15"
                  "format_every_cpp_source_is_clang_formatted=13" "report_quick_profile_is_generated_from_the_real_ftaudit=12"
                  "report_check_lock_passes_unchanged_verdicts_and_fails_a_mutated_rule=12"
                  "report_quick_profile_verdicts_equal_the_checked_in_lock=12"
                  "report_old_zeno_rule_contradicts_theorem2_on_real_runs=12"
                  "montecarlo_cli_sweep_killed_20_times_and_resumed_gives_the_same_bytes=10")
  string(REPLACE "=" ";" pair "${cost_test}")
  list(GET pair 0 name)
  list(GET pair 1 cost)
  if(TEST ${name})
    set_tests_properties(${name} PROPERTIES COST ${cost})
  endif()
endforeach()
# libFuzzer targets (FTAUDIT_FUZZ, the asan preset; scripts/fuzz.sh runs them).
if(FTAUDIT_FUZZ)
  add_subdirectory(fuzz)
endif()
# The asan preset's twins: a planted heap overflow and a planted signed overflow must be reported.
if(FTAUDIT_SANITIZE)
  ftaudit_gtest(asan_live_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/sanitizer/asan_live_test.cpp)
endif()
# ThreadSanitizer and UBSan under GCC (FTAUDIT_TSAN, the tsan preset, `make tsan`): the tests that run two threads
# (SpscRing, WorkerThread, the two-thread closed loop, the sweep pool) in one executable, so
# that the preset builds these six test files and not every test of sim_test and montecarlo_test.
if(FTAUDIT_TSAN)
  ftaudit_gtest(tsan_test
    SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/core/spsc_ring_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/core/worker_thread_test.cpp
            ${CMAKE_CURRENT_SOURCE_DIR}/sim/simulate_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cli/simulate_cli_test.cpp
            ${CMAKE_CURRENT_SOURCE_DIR}/montecarlo/pool_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/montecarlo/sweep_test.cpp
            ${CMAKE_CURRENT_SOURCE_DIR}/sanitizer/sanitizers_live_test.cpp
    LIBS ftaudit_montecarlo ftaudit_core
    ENV FTAUDIT_SOURCE_DIR=${PROJECT_SOURCE_DIR}
    TIMEOUT 600)
endif()
