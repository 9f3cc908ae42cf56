# libFuzzer targets of the front door: every parser of user input. Each
# NAME_fuzz.cpp defines LLVMFuzzerTestOneInput; its seed corpus is corpus/NAME/.
# Built with FTAUDIT_FUZZ (the asan preset, build-asan/fuzz/); run by scripts/fuzz.sh.
function(ftaudit_fuzzer name)
  add_executable(${name}_fuzz ${name}_fuzz.cpp)
  target_link_libraries(${name}_fuzz PRIVATE ${ARGN} ftaudit_warnings)
  target_compile_options(${name}_fuzz PRIVATE -fsanitize=fuzzer-no-link)
  target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name}_fuzz PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endfunction()

ftaudit_fuzzer(scenario_toml ftaudit_core)
ftaudit_fuzzer(set_value ftaudit_core)
ftaudit_fuzzer(range ftaudit_montecarlo ftaudit_core)
ftaudit_fuzzer(bounds_inputs ftaudit_lemmas ftaudit_core)
ftaudit_fuzzer(samples_csv ftaudit_montecarlo ftaudit_core)
ftaudit_fuzzer(box ftaudit_montecarlo ftaudit_core)
ftaudit_fuzzer(sweep_json ftaudit_montecarlo ftaudit_core)

# The dictionary generator (scripts/fuzz.sh: build-asan/fuzz/ftaudit.dict, -dict= of every target).
add_executable(fuzz_dict fuzz_dict.cpp)
target_link_libraries(fuzz_dict PRIVATE ftaudit_core ftaudit_warnings)
set_target_properties(fuzz_dict PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
