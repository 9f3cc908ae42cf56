# Benchmark of the reference closed loop (not a test): build/bench/bench_simulate.
add_executable(bench_simulate ${CMAKE_CURRENT_SOURCE_DIR}/bench_simulate.cpp)
target_link_libraries(bench_simulate PRIVATE ftaudit_core benchmark::benchmark ftaudit_warnings)
set_target_properties(bench_simulate PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
# The closed loop of order n: the laws' cost per order, the order-n loop against the n = 2 loop.
add_executable(bench_order_n ${CMAKE_CURRENT_SOURCE_DIR}/bench_order_n.cpp)
target_link_libraries(bench_order_n PRIVATE ftaudit_core benchmark::benchmark ftaudit_warnings)
set_target_properties(bench_order_n PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
