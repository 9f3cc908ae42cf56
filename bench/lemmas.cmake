# Benchmarks of the lemmas area: the four proofs (box counts as counters), the
# twins, and the cost of single MPFR-backed enclosures.
add_executable(bench_lemmas ${CMAKE_CURRENT_SOURCE_DIR}/bench_lemmas.cpp)
target_link_libraries(bench_lemmas PRIVATE ftaudit_lemmas benchmark::benchmark ftaudit_warnings)
set_target_properties(bench_lemmas PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
# The certified loop against the simulation of the same horizon (same-run ratio).
add_executable(bench_certify ${CMAKE_CURRENT_SOURCE_DIR}/bench_certify.cpp)
target_link_libraries(bench_certify PRIVATE ftaudit_lemmas benchmark::benchmark ftaudit_warnings)
set_target_properties(bench_certify PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
