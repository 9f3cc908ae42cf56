# Property tests of Lemmas 2-5: RapidCheck properties whose sides are
# outward-rounded enclosures (lemmas/interval), one source per lemma, and the
# mutated twins each property must refute. One executable (link time).
#
# Every true-lemma property runs FTAUDIT_PROPS_MAX_SUCCESS cases, passed in
# RC_PARAMS. The same number is compiled in as FTAUDIT_PROPS_MIN_SUCCESS and each
# property asserts that it really ran that many cases, so an RC_PARAMS that does
# not reach the test fails it (override locally with FTAUDIT_RC_MIN_SUCCESS=0).
# The sanitizer build runs fewer cases (ASan makes every case several times
# slower). Release: all 16 tests ~6 s on 2 cores.
# A fixed seed: CI runs the same cases every time (same inputs + seed => same
# output); vary it with -DFTAUDIT_PROPS_SEED=... or RC_PARAMS by hand.
set(FTAUDIT_PROPS_SEED 20250231 CACHE STRING "RapidCheck seed of the CI property runs")
if(FTAUDIT_SANITIZE)
  set(FTAUDIT_PROPS_MAX_SUCCESS 2000)
else()
  set(FTAUDIT_PROPS_MAX_SUCCESS 10000)
endif()
ftaudit_gtest(properties_lemmas
  SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/support/generators.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/support/property.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/lemmas/lemma2_young_props.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/lemmas/lemma3_power_sum_props.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/lemmas/lemma4_log_props.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/lemmas/lemma5_tanh_props.cpp
  LIBS ftaudit_lemmas rapidcheck
  ENV "RC_PARAMS=max_success=${FTAUDIT_PROPS_MAX_SUCCESS} seed=${FTAUDIT_PROPS_SEED}"
  TIMEOUT 120)
target_compile_definitions(properties_lemmas PRIVATE
  FTAUDIT_PROPS_MIN_SUCCESS=${FTAUDIT_PROPS_MAX_SUCCESS})
