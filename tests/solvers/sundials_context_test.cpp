// src/solvers/sundials_context.hpp: one context per object, freed with it.
#include "src/solvers/sundials_context.hpp"

#include <gtest/gtest.h>

#include <nvector/nvector_serial.h>

using ftaudit::sim::SundialsContext;

TEST(SundialsContext, CreatesAUsableContextPerObject) {
  const SundialsContext a, b;
  ASSERT_TRUE(a.ok());
  ASSERT_TRUE(b.ok());
  EXPECT_NE(a.get(), b.get());
  N_Vector v = N_VNew_Serial(3, a.get());  // a vector made in the context works
  ASSERT_NE(v, nullptr);
  N_VConst(2.0, v);
  EXPECT_EQ(N_VDotProd(v, v), 12.0);
  N_VDestroy(v);
}
