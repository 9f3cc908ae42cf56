ftaudit_gtest(core_error_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/core/error_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/core/vector_trig_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/core/spsc_ring_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/core/worker_thread_test.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/core/jet_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/core/sincos_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/core/text_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/core/stats_test.cpp
  LIBS ftaudit_core)
# Reference closed loop (src/): one executable for plant, control, sim and the simulate CLI.
ftaudit_gtest(sim_test
  SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/model/plant_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/model/order_n_plant_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/control/barrier_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/control/sigpow_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/control/virtual_law_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/control/trigger_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/control/observer_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/control/backstepping_n_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/scenario/scenario_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/scenario/unread_by_the_loop_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/sim/simulate_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/sim/control_updates_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/sim/output_schedule_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/sim/event_driver_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/sim/sample_grid_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/sim/run_failure_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/sim/point_check_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/sim/summary_io_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/sim/summary_n_io_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/sim/simulate_n_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/sim/closed_loop_n_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/sim/run_record_contract_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/solvers/fixed_step_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/solvers/plant_solver_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/solvers/interior_checks_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/solvers/radau5_scalar_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/solvers/sundials_codes_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/solvers/sundials_context_test.cpp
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
# The include graph (scripts/architecture.py): layers one way, no cycle, files under src/ at
# most 400 lines, docs/architecture.md's graph up to date; and its mutated twins.
add_test(NAME architecture_includes_point_down_the_layers_without_cycles
         COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/architecture.py --check)
add_test(NAME architecture_check_rejects_an_upward_include_a_cycle_and_a_long_file
         COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/architecture.py --self-test)
# The mutation run's list (tests/mutation/mutants.toml, docs/mutation.md): every mutant's snippet
# occurs exactly once in the tree; the twin: a stale mutant must be rejected.
add_test(NAME mutants_list_matches_the_tree
         COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/mutate.py --validate)
add_test(NAME mutants_list_check_rejects_a_stale_mutant
         COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/mutate.py --validate
                 --list-file ${PROJECT_SOURCE_DIR}/tests/mutation/fixtures/stale_mutant.toml)
set_tests_properties(mutants_list_check_rejects_a_stale_mutant PROPERTIES WILL_FAIL TRUE)
# No class with more than 15 data members (scripts/class_size.py, from clang's AST; plain
# records such as Summary are listed, not bound); the twin: a class of 16 must be rejected.
add_test(NAME classes_have_at_most_15_data_members
         COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/class_size.py --check)
add_test(NAME class_size_check_rejects_a_class_of_16_members
         COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/class_size.py --self-test)
set_tests_properties(class_size_check_rejects_a_class_of_16_members PROPERTIES WILL_FAIL TRUE)
# libclang parses the whole tree: once, in the release suite (not again under ASan).
set_tests_properties(classes_have_at_most_15_data_members class_size_check_rejects_a_class_of_16_members
                     PROPERTIES LABELS slow)
# Numbers in docs come from runs (scripts/docs_tables.py): the doc's generated blocks equal what
# the build gives. The twin computes every block with its own perturbation (a moved run, a moved
# record, cheaper settings): it passes only when each block differs from the doc, so no block's
# check can be erased behind another's.
# Hundreds of runs (sign patterns, tuned comparisons): `slow`, so the ASan preset (which excludes
# `slow`) does not repeat them with an instrumented ftaudit; the release suite checks the numbers.
ftaudit_docs_tables_test(NAME docs_tables_hold_the_numbers_the_build_gives TWIN docs_tables_check_rejects_a_moved_run
  TWIN_REGEX "docs_tables: every block differs under --perturb" LABELS slow TIMEOUT 600)
# The blocks of bounds and short runs again, each alone with its twin (a fraction of a second
# each): outside `slow`, so the ASan preset checks them with its instrumented ftaudit.
foreach(block parameter-keys bounds-numbers event-spread zeno-evidence bounds-theorem1 bounds-closed-loop
              bounds-theta-table lemma5-constant)
  ftaudit_docs_tables_test(NAME docs_tables_${block}_holds_the_build_s_numbers
    TWIN docs_tables_${block}_check_names_the_moved_block BLOCK ${block}
    TWIN_REGEX "block ${block} differs" TIMEOUT 120)
endforeach()
# No measured figure typed into the prose of README.md and docs/ (scripts/docs_figures.py): a
# time, rate or speed-up must come from a generated block. The twin is a doc with five typed
# figures (and code, a matrix size, a generated block that must not count): all five found.
add_test(NAME docs_prose_has_no_typed_figures COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/docs_figures.py)
add_test(NAME docs_figures_check_finds_every_typed_figure
  COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/docs_figures.py ${PROJECT_SOURCE_DIR}/tests/docs/typed_figures.md)
set_tests_properties(docs_figures_check_finds_every_typed_figure PROPERTIES
  PASS_REGULAR_EXPRESSION "docs_figures: 5 finding\\(s\\)")
set_tests_properties(docs_prose_has_no_typed_figures docs_figures_check_finds_every_typed_figure PROPERTIES TIMEOUT 30)
# Every scenario key the docs name is one `ftaudit simulate --help-keys` lists, and every option
# written after `ftaudit COMMAND` is one of that command's (scripts/docs_keys.py); the twin is a
# doc with three mistyped keys and two mistyped options (and a file name, a pattern, a
# placeholder, another program's option that must not count): all five found.
add_test(NAME docs_name_only_keys_the_tool_has
  COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/docs_keys.py --ftaudit $<TARGET_FILE:ftaudit>)
add_test(NAME docs_keys_check_finds_every_mistyped_key
  COMMAND python3 ${PROJECT_SOURCE_DIR}/scripts/docs_keys.py --ftaudit $<TARGET_FILE:ftaudit>
          ${PROJECT_SOURCE_DIR}/tests/docs/mistyped_keys.md)
set_tests_properties(docs_keys_check_finds_every_mistyped_key PROPERTIES
  PASS_REGULAR_EXPRESSION "docs_keys: 5 finding\\(s\\)")
set_tests_properties(docs_name_only_keys_the_tool_has docs_keys_check_finds_every_mistyped_key PROPERTIES TIMEOUT 30)
# docs/performance.md's benchmark figures are the committed record's (bench/results/current.json,
# scripts/bench_record.py): rendered from it alone, no benchmark runs, so fast and outside `slow`;
# the twin moves the naive loop's median by 10 % and must be named as differing.
ftaudit_docs_tables_test(NAME docs_tables_bench_figures_hold_the_recorded_run
  TWIN docs_tables_bench_figures_check_rejects_a_moved_figure BLOCK bench-figures
  TWIN_REGEX "block bench-figures differs" TIMEOUT 60)
ftaudit_docs_tables_test(NAME docs_tables_bench_targets_are_the_benchmarks_own
  TWIN docs_tables_bench_targets_check_rejects_a_moved_target BLOCK bench-targets
  TWIN_REGEX "block bench-targets differs" TIMEOUT 60)
# The certified loop's 20-s results (docs/certify.md): four certifications, two at a time (the
# arm's fixed-threshold one certifies all 20 s: several minutes of CPU, over 20 min of wall time
# on a loaded 2-core VM), so their own test (the default check above skips the block); the twin
# certifies at cheaper settings, which stop elsewhere, and must be caught. Label certify-docs:
# outside the release preset's CI run (CMakePresets.json), run by `ctest --test-dir build -L
# certify-docs` after a change to the certified loop (about 10 min on 2 idle cores).
ftaudit_docs_tables_test(NAME docs_tables_certify_results_hold_the_numbers_the_build_gives
  TWIN docs_tables_certify_results_check_rejects_cheaper_settings BLOCK certify-results
  LABELS "slow;certify-docs" TIMEOUT 2400 RUN_SERIAL)
# Every C++ source in clang-format's layout (.clang-format, column limit 120), and the check's
# twin: a badly laid out file must be named.
add_test(NAME format_every_cpp_source_is_clang_formatted
         COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/format.sh --check)
add_test(NAME format_check_names_a_badly_laid_out_file
         COMMAND bash -c "printf 'int  main( ) {return 0 ;}\\n' > ${CMAKE_BINARY_DIR}/format_twin.cpp && bash ${PROJECT_SOURCE_DIR}/scripts/format.sh --check ${CMAKE_BINARY_DIR}/format_twin.cpp")
set_tests_properties(format_check_names_a_badly_laid_out_file PROPERTIES WILL_FAIL TRUE)
# A check of the sources, not of the build: once, in the release suite (not again under ASan).
set_tests_properties(format_every_cpp_source_is_clang_formatted format_check_names_a_badly_laid_out_file
                     PROPERTIES LABELS slow)
# The comparison baselines (src/sim/simulate_baseline.hpp, docs/baselines.md): their loop, their
# own promises with mutated twins, the comparison record.
ftaudit_gtest(baseline_test
  SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/sim/baseline_checks_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/sim/simulate_baseline_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/sim/baseline_controller_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/sim/compare_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/control/fts_law_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/control/rbfnn_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/control/fteso_test.cpp
  LIBS ftaudit_core
  ENV FTAUDIT_SOURCE_DIR=${PROJECT_SOURCE_DIR}
  TIMEOUT 300)
