# Each area owns one file here (sim.cmake, lemmas.cmake, bounds.cmake,
# montecarlo.cmake, report.cmake) so that areas can grow without touching this
# list. Sources mirror the tree: src/x/foo.hpp <-> tests/x/foo_test.cpp,
# lemmas/x/foo.hpp <-> tests/lemmas/x/foo_test.cpp.
foreach(area sim lemmas bounds montecarlo report)
  include(${CMAKE_CURRENT_SOURCE_DIR}/${area}.cmake OPTIONAL)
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
