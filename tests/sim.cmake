ftaudit_gtest(core_error_test SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/core/error_test.cpp LIBS ftaudit_core)
