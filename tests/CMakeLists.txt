# Each area owns one file here (sim.cmake, lemmas.cmake, bounds.cmake,
# montecarlo.cmake, report.cmake) so that areas can grow without touching this
# list. Sources mirror the tree: src/x/foo.hpp <-> tests/x/foo_test.cpp,
# lemmas/x/foo.hpp <-> tests/lemmas/x/foo_test.cpp.
foreach(area sim lemmas bounds montecarlo report)
  include(${CMAKE_CURRENT_SOURCE_DIR}/${area}.cmake OPTIONAL)
endforeach()
# libFuzzer targets (FTAUDIT_FUZZ, the fuzz preset; scripts/fuzz.sh runs them).
if(FTAUDIT_FUZZ)
  add_subdirectory(fuzz)
endif()
