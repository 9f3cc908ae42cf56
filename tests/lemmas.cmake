# Tests of the lemmas area (lemmas/interval, lemmas/prover, lemmas/proofs):
# one executable, several sources (link time).
ftaudit_gtest(lemmas_test
  SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/lemmas/interval/interval_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/lemmas/interval/interval_trig_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/lemmas/prover/prover_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/lemmas/proofs/proofs_test.cpp
  LIBS ftaudit_lemmas
  TIMEOUT 120)
# The validated integrator (lemmas/reach): interval Taylor series, Lohner's method, its
# soundness suite and mutated twins, the certified closed loop.
ftaudit_gtest(reach_test
  SOURCES
    ${CMAKE_CURRENT_SOURCE_DIR}/lemmas/reach/taylor_test.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/lemmas/reach/lohner_test.cpp
  LIBS ftaudit_lemmas
  TIMEOUT 300)
