# cmake -DEXE=... -DARGS=a;b -DEXPECT_RC=n [-DEXPECT_OUT=s1;s2] -P cli_check.cmake
# Runs EXE ARGS, fails unless the exit code is EXPECT_RC and stdout contains every s_i.
execute_process(COMMAND ${EXE} ${ARGS} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL EXPECT_RC)
  message(FATAL_ERROR "exit code ${rc}, expected ${EXPECT_RC}\nstderr: ${err}")
endif()
foreach(s IN LISTS EXPECT_OUT)
  string(FIND "${out}" "${s}" pos)
  if(pos EQUAL -1)
    message(FATAL_ERROR "stdout lacks '${s}'")
  endif()
endforeach()
message(STATUS "ok: exit ${rc}")
