# Property tests of lemmas/bounds: grid containment of the settling-time
# enclosures over random parameter boxes, and refutation of the mutated twins.
# Fixed seed (same inputs => same cases); no shrinking (bounded run time).
if(FTAUDIT_SANITIZE)
  set(FTAUDIT_BOUNDS_CASES 15)
else()
  set(FTAUDIT_BOUNDS_CASES 60)
endif()
ftaudit_gtest(properties_bounds
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/bounds/bounds_props.cpp
  LIBS ftaudit_lemmas rapidcheck
  ENV "RC_PARAMS=max_success=${FTAUDIT_BOUNDS_CASES} seed=20251213 noshrink=1 verbose_progress=0"
  TIMEOUT 120)
