// The SUNDIALS return-code names (src/solvers/sundials_codes.hpp).
#include "src/solvers/sundials_codes.hpp"

#include <gtest/gtest.h>

TEST(CvodeCodes, ACodeNumberedAsCvodesIsNamedWithTheIntegratorsPrefixAndItsNumber) {
  EXPECT_EQ(ftaudit::cvode_numbered_name("DOPRI5", 0), "DOPRI5_SUCCESS (0)");
  EXPECT_EQ(ftaudit::cvode_numbered_name("DOPRI5", 2), "DOPRI5_ROOT_RETURN (2)");
  EXPECT_EQ(ftaudit::cvode_numbered_name("DOPRI5", -1), "DOPRI5_TOO_MUCH_WORK (-1)");
  EXPECT_EQ(ftaudit::cvode_numbered_name("DOPRI5", -12), "DOPRI5_RTFUNC_FAIL (-12)");
  EXPECT_EQ(ftaudit::cvode_numbered_name("DOPRI5", -22), "DOPRI5_ILL_INPUT (-22)");
  EXPECT_EQ(ftaudit::cvode_numbered_name("RADAU5", -3), "RADAU5_ERR_FAILURE (-3)");
  EXPECT_EQ(ftaudit::cvode_numbered_name("RADAU5", -4), "RADAU5_CONV_FAILURE (-4)");
  EXPECT_EQ(ftaudit::cvode_numbered_name("RADAU5", -999),
            "RADAU5_UNKNOWN (-999)");  // not a CVODE code
}
