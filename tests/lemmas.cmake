# Tests of the lemmas area (lemmas/interval, lemmas/prover, lemmas/proofs):
# one executable, several sources (link time).
ftaudit_gtest(lemmas_test
  SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/lemmas/interval/interval_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/lemmas/interval/interval_trig_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/lemmas/prover/prover_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/lemmas/proofs/proofs_test.cpp
  LIBS ftaudit_lemmas
  TIMEOUT 120)
# The validated integrator (lemmas/reach): interval Taylor series, Lohner's method, its
# soundness suite and mutated twins, the certified closed loop.
ftaudit_gtest(reach_test
  SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/lemmas/reach/taylor_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/lemmas/reach/lohner_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/lemmas/reach/certify_loop_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/lemmas/reach/enclosed_plant_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/lemmas/reach/enclosed_law_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/lemmas/reach/observer_enclosure_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/lemmas/reach/simulation_check_test.cpp
  LIBS ftaudit_lemmas
  TIMEOUT 300)
# certify's command line: bad input exits 2 naming the option, before any work.
ftaudit_cli_test(certify_cli_rejects_a_horizon_out_of_range_with_exit_code_2 EXIT 2
  ARGS certify --t-end 99 STDERR --t-end 99 "[0.01, 20]" TIMEOUT 60)
# an output file that cannot be written (/proc takes no new files, even from root) is refused
# before the 20-s certification starts (the test's timeout is far below that run's time)
ftaudit_cli_test(certify_cli_rejects_an_unwritable_tube_file_before_any_work EXIT 2
  ARGS certify --t-end 20 --tube /proc/ftaudit_tube.csv STDERR --tube /proc/ftaudit_tube.csv "can write" TIMEOUT 10)
ftaudit_cli_test(certify_cli_rejects_an_unknown_trigger_with_exit_code_2 EXIT 2
  ARGS certify --trigger ttm STDERR --trigger ttm "aetm | fixed" TIMEOUT 60)
ftaudit_cli_test(certify_cli_json_reports_horizon_events_and_margins EXIT 0
  ARGS certify --example numerical --t-end 0.1 --substeps 8 --json
  STDOUT certified_horizon_s reached_t_end event_list min_margin_lower constraints_proved simulation
  first_wrong_decision provenance TIMEOUT 60)
# certify --replay: a small sweep's violating row is a proved violation (its clean twin is not);
# a bad SWEEP_DIR, INDEX or a continuous-monitoring sweep exits 2 naming --replay.
# certify --box: a box outside the barrier, without e2, or with LO > HI exits 2 naming --box
ftaudit_cli_test(certify_box_rejects_a_box_beyond_the_barrier_with_exit_code_2 EXIT 2
  ARGS certify --box e1=0.5:0.95,e2=0:1 STDERR --box e1=0.5:0.95,e2=0:1 "(-0.9, 0.9)" TIMEOUT 60)
ftaudit_cli_test(certify_box_rejects_a_box_without_e2_with_exit_code_2 EXIT 2
  ARGS certify --box e1=0.5:0.6 STDERR --box e1=0.5:0.6 e1=LO:HI,e2=LO:HI TIMEOUT 60)
ftaudit_cli_test(certify_box_rejects_lo_above_hi_with_exit_code_2 EXIT 2
  ARGS certify --box e1=0.6:0.5,e2=0:1 STDERR --box e1=0.6:0.5,e2=0:1 "LO <= HI" TIMEOUT 60)
ftaudit_cli_test(certify_box_rejects_a_depth_out_of_range_with_exit_code_2 EXIT 2
  ARGS certify --box e1=0.5:0.6,e2=0:1 --max-depth 99 STDERR --max-depth 99 "[0, 24]" TIMEOUT 60)
ftaudit_cli_test(certify_box_json_reports_leaves_and_volume_fractions EXIT 0
  ARGS certify --box e1=0.5999999:0.6000001,e2=-0.0000001:0.0000001 --t-end 0.01 --max-depth 1 --order 10
       --substeps 8 --observer-substeps 100 --json
  STDOUT volume_fraction leaves counts reproduce TIMEOUT 60)
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME certify_replay_proves_a_sweep_violation_and_refuses_bad_specs
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/lemmas/reach/certify_replay_test.py $<TARGET_FILE:ftaudit>)
  set_tests_properties(certify_replay_proves_a_sweep_violation_and_refuses_bad_specs PROPERTIES TIMEOUT 300)
  add_test(NAME certify_box_cli_tiles_the_box_and_draws_its_plane
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/lemmas/reach/certify_box_test.py $<TARGET_FILE:ftaudit>
            ${PROJECT_SOURCE_DIR})
  set_tests_properties(certify_box_cli_tiles_the_box_and_draws_its_plane PROPERTIES TIMEOUT 300)
  # certify on the robot arm: the point run, --replay of an arm sweep, --box-around; the twin: an
  # example the certified loop does not model exits 2 naming --example (and --replay)
  add_test(NAME certify_arm_cli_certifies_the_arm_its_sweep_rows_and_boxes_and_refuses_other_examples
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/lemmas/reach/certify_arm_cli_test.py $<TARGET_FILE:ftaudit>)
  set_tests_properties(certify_arm_cli_certifies_the_arm_its_sweep_rows_and_boxes_and_refuses_other_examples
    PROPERTIES TIMEOUT 300)
endif()
