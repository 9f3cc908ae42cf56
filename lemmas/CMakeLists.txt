# ftaudit_lemmas: rigorous interval core (Boost.Numeric.Interval with
# MPFR-backed transcendental functions), the branch-and-bound prover, the proofs
# of Lemmas 2-5 and the settling-time / convergence-set enclosures (Lemma 1,
# Theorems 1-2). Compiled with -frounding-math, which consumers inherit.
ftaudit_library(ftaudit_lemmas ${CMAKE_CURRENT_SOURCE_DIR}
  ftaudit_core Boost::headers PkgConfig::MPFR)
get_target_property(_type ftaudit_lemmas TYPE)
if(_type STREQUAL "INTERFACE_LIBRARY")
  target_compile_options(ftaudit_lemmas INTERFACE -frounding-math)
else()
  target_compile_options(ftaudit_lemmas PUBLIC -frounding-math)
endif()
