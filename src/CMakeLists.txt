# ftaudit_core: the reference closed loop (plants, barrier Lyapunov functions,
# virtual laws, FTDO, event trigger, CVODE simulation, configuration, CLI of
# `simulate`). Every other folder links against it; it links none of them.
ftaudit_library(ftaudit_core ${CMAKE_CURRENT_SOURCE_DIR}
  Eigen3::Eigen SUNDIALS::cvode SUNDIALS::arkode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense
  SUNDIALS::sunlinsoldense nlohmann_json::nlohmann_json tomlplusplus::tomlplusplus
  CLI11::CLI11 Threads::Threads)
# glibc's vector math library (src/core/vector_trig.cpp, TrigMath::libmvec), x86-64 only.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  target_link_libraries(ftaudit_core PUBLIC mvec)
endif()
