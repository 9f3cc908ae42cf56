# Helpers shared by every folder.
#
# ftaudit_library(NAME DIR LIBS...): a static library from every .cpp under DIR
#   (CONFIGURE_DEPENDS glob: each folder's owner adds files without touching
#   this file), include root = repository root, so headers are included as
#   "src/control/barrier.hpp", "lemmas/interval/interval.hpp".
# ftaudit_gtest(NAME SOURCES... LIBS... [ENV k=v...] [LABELS l...]): a GoogleTest
#   executable registered in CTest test by test.
# Precompiled headers (FTAUDIT_PCH, on in the asan preset only): the standard and third-party
#   headers that most translation units parse (nlohmann/json; gtest and rapidcheck in the tests)
#   are parsed once per library and per test executable of two or more sources, not once per
#   file. Under clang (asan) this saves about 15 % of the build's CPU time; under GCC (release,
#   tsan) its 100-130 MB precompiled headers cost as much to load as they save.
# ftaudit_cli_test(NAME EXIT rc ARGS a... [STDOUT s...] [STDERR e...] [TIMEOUT s]): a CTest
#   test that runs `ftaudit ARGS` through tests/lemmas/bounds/cli_check.cmake and fails unless
#   it exits with rc, its stdout holds every s and its stderr every e.
set(FTAUDIT_PCH_HEADERS <algorithm> <array> <cmath> <cstddef> <cstdint> <filesystem> <fstream>
  <functional> <iostream> <limits> <map> <memory> <optional> <set> <sstream> <stdexcept> <string>
  <utility> <vector> <nlohmann/json.hpp>)

# ftaudit_front_ends_at_o1(SOURCES...): the command-line front ends among SOURCES (*_cli.cpp,
#   cli.cpp, cli_common.cpp: CLI11 parsing and dispatch to the libraries, no numerical loop)
#   compile at -O1 in the Release build: CLI11 is header-only, and most of these files' -O3
#   build time goes to optimising its parser, which runs once per command.
function(ftaudit_front_ends_at_o1)
  set(front_ends ${ARGN})
  list(FILTER front_ends INCLUDE REGEX "(_cli|/cli|/cli_common|/app/main)\\.cpp$")
  if(front_ends AND CMAKE_BUILD_TYPE STREQUAL "Release")
    set_source_files_properties(${front_ends} PROPERTIES COMPILE_OPTIONS -O1)
  endif()
endfunction()

function(ftaudit_library name dir)
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${dir}/*.cpp)
  list(FILTER srcs EXCLUDE REGEX "/app/")
  if(srcs)
    add_library(${name} STATIC ${srcs})
    target_include_directories(${name} PUBLIC ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
  else()
    add_library(${name} INTERFACE)
    target_include_directories(${name} INTERFACE ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
  endif()
  add_dependencies(${name} ftaudit_commit)
  ftaudit_front_ends_at_o1(${srcs})
  if(srcs)
    target_link_libraries(${name} PUBLIC ${ARGN})
    target_link_libraries(${name} PRIVATE ftaudit_warnings)
    if(FTAUDIT_PCH)
      target_precompile_headers(${name} PRIVATE ${FTAUDIT_PCH_HEADERS})
    endif()
    if(FTAUDIT_FUZZ)  # libFuzzer's coverage of the code the fuzz targets reach (tests/fuzz)
      target_compile_options(${name} PRIVATE -fsanitize=fuzzer-no-link)
    endif()
  else()
    target_link_libraries(${name} INTERFACE ${ARGN})
  endif()
endfunction()

function(ftaudit_gtest name)
  cmake_parse_arguments(T "" "TIMEOUT" "SOURCES;LIBS;ENV;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main ftaudit_warnings)
  list(LENGTH T_SOURCES n_sources)
  if(FTAUDIT_PCH AND n_sources GREATER 1)
    set(pch ${FTAUDIT_PCH_HEADERS} <gtest/gtest.h>)
    if(rapidcheck IN_LIST T_LIBS)
      list(APPEND pch <rapidcheck.h>)
    endif()
    target_precompile_headers(${name} PRIVATE ${pch})
  endif()
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  set(props TIMEOUT ${T_TIMEOUT})
  if(T_ENV)
    # Escape the list separators so several k=v pairs survive the flattening
    # of PROPERTIES into gtest_discover_tests' generated CTest script.
    string(REPLACE ";" "\\;" _env "${T_ENV}")
    list(APPEND props ENVIRONMENT "${_env}")
  endif()
  if(T_LABELS)
    list(APPEND props LABELS "${T_LABELS}")
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    WORKING_DIRECTORY ${PROJECT_BINARY_DIR}
    PROPERTIES ${props})
endfunction()

function(ftaudit_cli_test name)
  cmake_parse_arguments(PARSE_ARGV 1 T "" "EXIT;TIMEOUT" "ARGS;STDOUT;STDERR")
  # Each list is one -D argument of the script; its separators are escaped so that it stays one
  # argument when ${cmd} is expanded into add_test's COMMAND.
  string(REPLACE ";" "\\;" args "${T_ARGS}")
  set(cmd ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:ftaudit> -DEXPECT_RC=${T_EXIT} "-DARGS=${args}")
  if(DEFINED T_STDOUT)
    string(REPLACE ";" "\\;" out "${T_STDOUT}")
    list(APPEND cmd "-DEXPECT_OUT=${out}")
  endif()
  if(DEFINED T_STDERR)
    string(REPLACE ";" "\\;" err "${T_STDERR}")
    list(APPEND cmd "-DEXPECT_ERR=${err}")
  endif()
  add_test(NAME ${name} COMMAND ${cmd} -P ${PROJECT_SOURCE_DIR}/tests/lemmas/bounds/cli_check.cmake)
  if(T_TIMEOUT)
    set_tests_properties(${name} PROPERTIES TIMEOUT ${T_TIMEOUT})
  endif()
endfunction()

# A generated-docs check and its mutated twin (scripts/docs_tables.py): NAME runs `--check`
# (with `--block BLOCK` when given), TWIN runs the same with `--perturb`, which must fail: with
# TWIN_REGEX, by printing it (the block named as differing), else by a non-zero exit.
function(ftaudit_docs_tables_test)
  cmake_parse_arguments(PARSE_ARGV 0 T "RUN_SERIAL" "NAME;TWIN;BLOCK;TWIN_REGEX;TIMEOUT" "LABELS")
  set(cmd python3 ${PROJECT_SOURCE_DIR}/scripts/docs_tables.py --ftaudit $<TARGET_FILE:ftaudit> --check)
  if(T_BLOCK)
    list(APPEND cmd --block ${T_BLOCK})
  endif()
  add_test(NAME ${T_NAME} COMMAND ${cmd})
  add_test(NAME ${T_TWIN} COMMAND ${cmd} --perturb)
  if(T_TWIN_REGEX)
    set_tests_properties(${T_TWIN} PROPERTIES PASS_REGULAR_EXPRESSION "${T_TWIN_REGEX}")
  else()
    set_tests_properties(${T_TWIN} PROPERTIES WILL_FAIL TRUE)
  endif()
  set(props TIMEOUT ${T_TIMEOUT})
  if(T_LABELS)
    list(APPEND props LABELS "${T_LABELS}")
  endif()
  if(T_RUN_SERIAL)
    list(APPEND props RUN_SERIAL TRUE)
  endif()
  set_tests_properties(${T_NAME} ${T_TWIN} PROPERTIES ${props})
endfunction()
