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
add_test(NAME bounds_cli_json_has_printed_and_corrected_entries_for_both_examples
  COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:ftaudit> -DEXPECT_RC=0
          "-DARGS=bounds;--json"
          "-DEXPECT_OUT=theorem1_T1;theorem2_T;theorem2_Xi;printed;corrected;numerical;robot-arm;tradeoff;errata;provenance"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/lemmas/bounds/cli_check.cmake)
add_test(NAME bounds_cli_rejects_a_reversed_interval_with_exit_code_2
  COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:ftaudit> -DEXPECT_RC=2
          "-DARGS=bounds;--set;observer.kd=[16,14]"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/lemmas/bounds/cli_check.cmake)
add_test(NAME bounds_cli_rejects_an_unknown_example_with_exit_code_2
  COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:ftaudit> -DEXPECT_RC=2
          "-DARGS=bounds;--example;pendulum"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/lemmas/bounds/cli_check.cmake)
set_tests_properties(bounds_cli_json_has_printed_and_corrected_entries_for_both_examples
  bounds_cli_rejects_a_reversed_interval_with_exit_code_2
  bounds_cli_rejects_an_unknown_example_with_exit_code_2 PROPERTIES TIMEOUT 60)
