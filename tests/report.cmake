# Report tests: Python 3 stdlib scripts under tests/report/, label `report`.
# The synthetic-fixture tests check the generator's machinery; the `report_quick`
# fixture runs the quick report on the real ftaudit, and the tests that need it
# check the schema, the reproduce commands and the mutated claims on real runs.
set(_rep ${CMAKE_CURRENT_SOURCE_DIR}/report)
set(_repdir ${CMAKE_BINARY_DIR}/report-test)

add_test(NAME report_compare_lists_a_flipped_verdict_and_a_moved_number_and_nothing_else
         COMMAND python3 ${_rep}/test_compare.py)
add_test(NAME report_schema_validator_rejects_every_mutated_report
         COMMAND python3 ${_rep}/test_schema.py)
add_test(NAME report_errata_of_reconstruction_and_bounds_docs_are_all_parsed
         COMMAND python3 ${_rep}/test_errata_sources.py)
add_test(NAME report_rules_judge_mutated_claims_false_and_missing_data_untested
         COMMAND python3 ${_rep}/test_rules.py)
add_test(NAME report_generator_judges_every_claim_on_synthetic_outputs
         COMMAND python3 ${_rep}/test_report_fake.py)
add_test(NAME report_comparison_figures_overlay_every_method_and_each_verdict_is_reachable
         COMMAND python3 ${_rep}/test_compare_report.py)
add_test(NAME report_certify_stage_grades_proved_on_the_horizon_and_cites_the_certified_counterexample
         COMMAND python3 ${_rep}/test_certify_stage.py)
add_test(NAME report_a_key_missing_from_a_run_output_fails_naming_the_run_and_the_key
         COMMAND python3 ${_rep}/test_strict_keys.py)
add_test(NAME report_quick_profile_is_generated_from_the_real_ftaudit
         COMMAND python3 ${_rep}/test_report_real.py generate --ftaudit $<TARGET_FILE:ftaudit> --dir ${_repdir})
add_test(NAME report_quick_report_validates_and_judges_every_claim
         COMMAND python3 ${_rep}/test_report_real.py schema --dir ${_repdir})
add_test(NAME report_every_reproduce_command_gives_the_cited_numbers
         COMMAND python3 ${_rep}/test_report_real.py reproduce --ftaudit $<TARGET_FILE:ftaudit> --dir ${_repdir})
add_test(NAME report_mutated_claims_are_judged_false_on_real_runs
         COMMAND python3 ${_rep}/test_report_real.py mutated --dir ${_repdir})
add_test(NAME report_check_lock_passes_unchanged_verdicts_and_fails_a_mutated_rule
         COMMAND python3 ${_rep}/test_lock.py)
add_test(NAME report_quick_profile_verdicts_equal_the_checked_in_lock
         COMMAND env FTAUDIT=$<TARGET_FILE:ftaudit> bash ${CMAKE_SOURCE_DIR}/scripts/report.sh --quick --no-figures
                 --check-lock --out ${CMAKE_BINARY_DIR}/report-lock-check)
add_test(NAME report_check_lock_fails_when_a_claims_rule_is_mutated_on_real_runs
         COMMAND python3 ${_rep}/test_lock.py --ftaudit $<TARGET_FILE:ftaudit>)
add_test(NAME report_every_rule_of_the_registry_is_false_on_a_fixture
         COMMAND python3 ${_rep}/test_rules_can_fail.py)
add_test(NAME report_claims_on_one_statement_and_reading_must_agree_and_the_check_can_fail
         COMMAND python3 ${_rep}/test_consistency.py)
add_test(NAME report_old_zeno_rule_contradicts_theorem2_on_real_runs
         COMMAND python3 ${_rep}/test_report_real.py consistency --ftaudit $<TARGET_FILE:ftaudit> --dir ${_repdir})
add_test(NAME report_inverse_search_decides_unspecified_numbers
         COMMAND python3 ${_rep}/test_inverse.py)
add_test(NAME report_html_renders_in_headless_chromium_with_every_figure
         COMMAND python3 ${_rep}/test_html_chromium.py --dir ${_repdir}
                 --screenshots ${CMAKE_SOURCE_DIR}/docs/report-screenshots)

set_tests_properties(report_quick_profile_is_generated_from_the_real_ftaudit PROPERTIES
  FIXTURES_SETUP report_quick TIMEOUT 180)
set_tests_properties(report_quick_report_validates_and_judges_every_claim
  report_every_reproduce_command_gives_the_cited_numbers
  report_mutated_claims_are_judged_false_on_real_runs
  report_old_zeno_rule_contradicts_theorem2_on_real_runs
  report_html_renders_in_headless_chromium_with_every_figure PROPERTIES
  FIXTURES_REQUIRED report_quick)
set_tests_properties(report_html_renders_in_headless_chromium_with_every_figure PROPERTIES
  SKIP_RETURN_CODE 77 TIMEOUT 240)
set_tests_properties(
  report_check_lock_passes_unchanged_verdicts_and_fails_a_mutated_rule
  report_inverse_search_decides_unspecified_numbers
  report_quick_profile_verdicts_equal_the_checked_in_lock
  report_check_lock_fails_when_a_claims_rule_is_mutated_on_real_runs
  report_every_rule_of_the_registry_is_false_on_a_fixture
  report_claims_on_one_statement_and_reading_must_agree_and_the_check_can_fail
  report_old_zeno_rule_contradicts_theorem2_on_real_runs
  report_errata_of_reconstruction_and_bounds_docs_are_all_parsed
  report_schema_validator_rejects_every_mutated_report
  report_compare_lists_a_flipped_verdict_and_a_moved_number_and_nothing_else
  report_rules_judge_mutated_claims_false_and_missing_data_untested
  report_generator_judges_every_claim_on_synthetic_outputs
  report_comparison_figures_overlay_every_method_and_each_verdict_is_reachable
  report_a_key_missing_from_a_run_output_fails_naming_the_run_and_the_key
  report_quick_profile_is_generated_from_the_real_ftaudit
  report_quick_report_validates_and_judges_every_claim
  report_every_reproduce_command_gives_the_cited_numbers
  report_mutated_claims_are_judged_false_on_real_runs
  report_html_renders_in_headless_chromium_with_every_figure
  PROPERTIES LABELS report)
set_tests_properties(report_generator_judges_every_claim_on_synthetic_outputs PROPERTIES TIMEOUT 300)
# The tests on the real ftaudit run dozens of simulations: `slow`, so the ASan preset
# (which excludes `slow`) does not run them with an instrumented ftaudit.
set_tests_properties(
  report_quick_profile_is_generated_from_the_real_ftaudit
  report_quick_report_validates_and_judges_every_claim
  report_every_reproduce_command_gives_the_cited_numbers
  report_mutated_claims_are_judged_false_on_real_runs
  report_old_zeno_rule_contradicts_theorem2_on_real_runs
  report_quick_profile_verdicts_equal_the_checked_in_lock
  report_check_lock_fails_when_a_claims_rule_is_mutated_on_real_runs
  report_html_renders_in_headless_chromium_with_every_figure
  PROPERTIES LABELS "report;slow")
set_tests_properties(report_quick_profile_verdicts_equal_the_checked_in_lock
  report_check_lock_fails_when_a_claims_rule_is_mutated_on_real_runs PROPERTIES TIMEOUT 240)
set_tests_properties(report_every_reproduce_command_gives_the_cited_numbers PROPERTIES TIMEOUT 300)
