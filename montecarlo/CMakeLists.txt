# ftaudit_montecarlo: samplers, the deterministic parallel sweep, sharding and
# merging, per-sample metrics, verdicts and NLopt falsification.
ftaudit_library(ftaudit_montecarlo ${CMAKE_CURRENT_SOURCE_DIR}
  ftaudit_core Boost::headers NLopt::nlopt Threads::Threads)
