# Tests of lemmas/bounds: enclosures vs 256-bit MPFR and 60-digit Python
# decimal references (tests/lemmas/bounds/reference/bounds_reference.py, regenerate
# with `python3 bounds_reference.py > bounds_reference.json`), mutated twins,
# input validation, and the comparison with the reference closed loop.
ftaudit_gtest(bounds_test
  SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/lemmas/bounds/bounds_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/lemmas/bounds/closed_loop_test.cpp
  LIBS ftaudit_lemmas
  TIMEOUT 120)
target_compile_definitions(bounds_test PRIVATE
  FTAUDIT_BOUNDS_REFERENCE_JSON="${CMAKE_CURRENT_SOURCE_DIR}/lemmas/bounds/reference/bounds_reference.json")

# The CLI itself: JSON with both forms for both examples, and exit code 2 on bad input.
ftaudit_cli_test(bounds_cli_json_has_printed_and_corrected_entries_for_both_examples EXIT 0
  ARGS bounds --json
  STDOUT theorem1_T1 theorem2_T theorem2_Xi printed corrected numerical robot-arm tradeoff errata provenance
  TIMEOUT 60)
ftaudit_cli_test(bounds_cli_rejects_a_reversed_interval_with_exit_code_2 EXIT 2
  ARGS bounds --set observer.kd=[16,14] TIMEOUT 60)
ftaudit_cli_test(bounds_cli_rejects_an_unknown_example_with_exit_code_2 EXIT 2
  ARGS bounds --example pendulum TIMEOUT 60)

# Theorem 2 for any n: --n N (2..16) and the order-n table (--n-table); bad n exits 2 naming
# --n, the value as typed and the range.
ftaudit_cli_test(bounds_cli_order_3_json_entries_carry_n EXIT 0
  ARGS bounds --example numerical --n 3 --json
  STDOUT "\"n\": 3" theorem2_T k_i1 steps_beyond_2 TIMEOUT 60)
ftaudit_cli_test(bounds_cli_n_table_shows_where_the_printed_bounds_are_unsound EXIT 0
  ARGS bounds --example numerical --n-table
  STDOUT "| 1 | 9 |" unsound conservative "first rigorously unsound at n = 9" "below the corrected T at n = 50"
  TIMEOUT 60)
ftaudit_cli_test(bounds_cli_n_table_json EXIT 0
  ARGS bounds --example numerical --n-table --json
  STDOUT first_unsound T_printed T_corrected gamma2_corrected eq68 theorem2_n_table theorem2_n_first_unsound
  TIMEOUT 60)
foreach(bad 0 1 17 3.5 abc)
  ftaudit_cli_test(bounds_cli_rejects_order_${bad}_with_exit_code_2 EXIT 2
    ARGS bounds --n ${bad} STDERR "--n = ${bad}" "an integer in [2, 16]" TIMEOUT 60)
endforeach()
ftaudit_cli_test(bounds_cli_rejects_n_table_with_simulate_with_exit_code_2 EXIT 2
  ARGS bounds --n-table --simulate STDERR --n-table TIMEOUT 60)
# The n-table of docs/bounds.md is the build's (scripts/docs_tables.py, block bounds-n-table); the
# twin moves k22 by 1e-7 and must differ.
ftaudit_docs_tables_test(NAME docs_bounds_n_table_holds_the_numbers_the_build_gives
  TWIN docs_bounds_n_table_check_rejects_a_moved_gain BLOCK bounds-n-table TIMEOUT 120)
