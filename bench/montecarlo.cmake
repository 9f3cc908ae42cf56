# Sweep throughput: scripts/bench.sh runs build/bench/bench_*.
add_executable(bench_sweep ${CMAKE_CURRENT_SOURCE_DIR}/bench_sweep.cpp)
target_link_libraries(bench_sweep PRIVATE ftaudit_montecarlo ftaudit_core benchmark::benchmark ftaudit_warnings)
set_target_properties(bench_sweep PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
