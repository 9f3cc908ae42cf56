#include "src/core/error.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "src/core/provenance.hpp"

TEST(Error, ThrowUnlessNamesFieldValueAndRange) {
  try {
    FTAUDIT_THROW_UNLESS(0.5 > 1.0, "v", 1.5, "(0, 1)");
    FAIL() << "no throw";
  } catch (const ftaudit::InvalidParameter& e) {
    EXPECT_EQ(e.field(), "v");
    EXPECT_EQ(e.value(), "1.5");
    EXPECT_EQ(e.allowed(), "(0, 1)");
    EXPECT_NE(std::string(e.what()).find("v = 1.5"), std::string::npos);
  }
}

// A huge value is cut to 200 characters with its length; a short one is kept whole.
TEST(Error, AHugeValueIsCutTo200CharactersWithItsLength) {
  const ftaudit::InvalidParameter big("sim.monitor", std::string(10 * 1024 * 1024, 'x'), "continuous | sampled");
  EXPECT_EQ(big.value(), std::string(200, 'x') + "... (10485760 characters)");
  EXPECT_LT(std::string(big.what()).size(), 400U);
  const ftaudit::InvalidParameter small("n", std::string(200, '9'), "1..1e9");
  EXPECT_EQ(small.value(), std::string(200, '9'));
}

TEST(Error, ThrowUnlessPassesWhenConditionHolds) {
  EXPECT_NO_THROW(FTAUDIT_THROW_UNLESS(true, "v", 0.5, "(0, 1)"));
}

TEST(Provenance, RecordsCommitAndLibraries) {
  const auto j = ftaudit::provenance_json();
  EXPECT_FALSE(j.at("commit").get<std::string>().empty());
  EXPECT_TRUE(j.at("libraries").contains("sundials"));
}
