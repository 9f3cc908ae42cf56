# ftaudit: numerical and rigorous audit of Zhang et al., "Fixed-Time Adaptive
# Event-Triggered Control for Uncertain Nonlinear Systems Under Full-State
# Constraints", Actuators 2025, 14, 231.
#
# One library target per top-level folder:
#   ftaudit_core        (src/)        reference closed loop; links nothing of ours
#   ftaudit_lemmas      (lemmas/)     interval core, proofs, settling-time bounds
#   ftaudit_montecarlo  (montecarlo/) sweeps and falsification
# The executable `ftaudit` (src/app/main.cpp) is the only target that links all
# three; nothing in src/ outside src/app includes lemmas/ or montecarlo/.
cmake_minimum_required(VERSION 3.25)
project(ftaudit VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(FTAUDIT_WERROR "Treat warnings as errors" ON)
option(FTAUDIT_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(FTAUDIT_TSAN "Build with ThreadSanitizer and UBSan (GCC)" OFF)
option(FTAUDIT_BUILD_BENCH "Build the Google Benchmark programs in bench/" ON)
option(FTAUDIT_PCH "Precompiled headers for the libraries and the test executables (cmake/FtauditTargets.cmake; the asan preset)" OFF)
option(FTAUDIT_FUZZ "Build the libFuzzer targets of tests/fuzz (clang and FTAUDIT_SANITIZE; the asan preset)" OFF)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(SUNDIALS 6.4 REQUIRED COMPONENTS cvode arkode nvecserial sunmatrixdense sunlinsoldense)
find_package(GTest REQUIRED)
find_package(rapidcheck REQUIRED)
find_package(benchmark REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 2.0 REQUIRED)
find_package(tomlplusplus 3 REQUIRED)
find_package(NLopt REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MPFR REQUIRED IMPORTED_TARGET mpfr)

# Warnings for every target of ours (third-party headers come in as SYSTEM).
add_library(ftaudit_warnings INTERFACE)
target_compile_options(ftaudit_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
  -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual -Wconversion
  -Wno-sign-conversion -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough)
if(FTAUDIT_WERROR)
  target_compile_options(ftaudit_warnings INTERFACE -Werror)
endif()
# No fused multiply-add contraction: GCC's ISO mode (-std=c++20) does not contract a * b + c,
# clang does by default (-ffp-contract=on, also when it folds constants), which changes the bits
# of the closed loop and its pinned outputs (tests/answers/output_digests.py) in the asan preset.
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  add_compile_options(-ffp-contract=off)
endif()
if(FTAUDIT_SANITIZE)  # the asan preset (clang-14; `make asan`, `make fuzz`)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
# The libFuzzer targets of tests/fuzz (scripts/fuzz.sh, docs/reliability.md), built in the
# sanitizer tree: libFuzzer's coverage (-fsanitize=fuzzer-no-link) on the three libraries and
# the fuzz targets only (cmake/FtauditTargets.cmake, tests/fuzz), not on the tests.
if(FTAUDIT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang" OR NOT FTAUDIT_SANITIZE)
    message(FATAL_ERROR "FTAUDIT_FUZZ needs clang and FTAUDIT_SANITIZE (cmake --preset asan)")
  endif()
endif()
if(FTAUDIT_TSAN)  # the tsan preset (`make tsan`, the last stage of .ci/run): GCC's ThreadSanitizer and UBSan
  # without UBSan's vptr check: it probes memory through pipe() (IsAccessibleMemoryRange in the
  # sanitizer runtime), and ThreadSanitizer reports two threads probing at once as a data race
  # inside the runtimes (seen in CI, PoolStream.WorkersWaitInsteadOfRunningAheadOfTheWriter). The
  # asan preset keeps every UBSan check.
  add_compile_options(-fsanitize=thread,undefined -fno-sanitize=vptr -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread,undefined -fno-sanitize=vptr)
endif()

# Commit, compiler and library versions for provenance (src/core/provenance.hpp).
add_custom_target(ftaudit_commit ALL
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${CMAKE_BINARY_DIR}/generated/ftaudit_commit.hpp
          -P ${CMAKE_SOURCE_DIR}/cmake/GitCommit.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/ftaudit_commit.hpp
  COMMENT "Recording git commit")

include(cmake/FtauditTargets.cmake)

add_subdirectory(src)
add_subdirectory(lemmas)
add_subdirectory(montecarlo)

add_executable(ftaudit src/app/main.cpp)
ftaudit_front_ends_at_o1(${PROJECT_SOURCE_DIR}/src/app/main.cpp)
target_link_libraries(ftaudit PRIVATE ftaudit_montecarlo ftaudit_lemmas ftaudit_core
  CLI11::CLI11 ftaudit_warnings)
set_target_properties(ftaudit PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

enable_testing()
include(GoogleTest)
add_subdirectory(tests)
add_subdirectory(properties)
if(FTAUDIT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
