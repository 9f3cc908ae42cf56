// Tests of lemmas/prover/prover.hpp: the three outcomes as values, witnesses
// that really violate the claim, tight points that bisection alone cannot close.
#include "lemmas/prover/prover.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace ia = ftaudit::lemmas::ia;
namespace pv = ftaudit::lemmas::prover;
using ia::Interval;

namespace {

const Interval kOne(1.0);

/// x^2 - 2x + 1 >= 0 (tight at x = 1), written with the dependency problem.
pv::Claim square_claim(double lo, double hi, bool with_gradient) {
  pv::Claim c;
  c.name = "x^2 - 2x + 1 >= 0";
  c.variables = {"x"};
  c.domain = {Interval(lo, hi)};
  c.value = [](const pv::Box& b) { return b[0] * b[0] - Interval(2.0) * b[0] + kOne; };
  if (with_gradient) {
    c.gradient = [](const pv::Box& b) { return std::vector<Interval>{Interval(2.0) * b[0] - Interval(2.0)}; };
  }
  return c;
}

}  // namespace

TEST(Prover, ProvesATightClaimWhenTheEqualityPointIsAFaceOfABox) {
  const pv::Result r = pv::prove(square_claim(0.0, 2.0, true));
  EXPECT_EQ(r.status, pv::Status::proved) << r.why;
  EXPECT_GT(r.rules.monotone_face, 0u);
  EXPECT_LT(r.boxes, 20u);
}

TEST(Prover, LeavesATightInteriorPointUndecidedWithAReasonInsteadOfGuessing) {
  pv::Options o;
  o.max_depth = 30;
  const pv::Result r = pv::prove(square_claim(0.0, 3.0, true), o);
  EXPECT_EQ(r.status, pv::Status::undecided);
  EXPECT_GT(r.remaining_count, 0u);
  ASSERT_FALSE(r.remaining.empty());
  for (const pv::Box& b : r.remaining) {  // only boxes next to the tight point x = 1 remain
    EXPECT_LT(std::abs(b[0].lower() - 1.0), 1e-3) << ia::to_string(b[0]);
  }
  EXPECT_NE(r.why.find("depth"), std::string::npos) << r.why;
}

TEST(Prover, TightPointIsNotClosedByBisectionAlone) {
  pv::Options o;
  o.max_boxes = 20000;
  const pv::Result r = pv::prove(square_claim(0.0, 2.0, false), o);
  EXPECT_EQ(r.status, pv::Status::undecided);
}

TEST(Prover, RefutesAFalseClaimWithAWitnessOnWhichTheClaimCertainlyFails) {
  pv::Claim c;
  c.name = "x - 0.75 >= 0";
  c.variables = {"x"};
  c.domain = {Interval(0.0, 1.0)};
  c.value = [](const pv::Box& b) { return b[0] - ia::enclose_decimal("0.75"); };
  const pv::Result r = pv::prove(c);
  ASSERT_EQ(r.status, pv::Status::refuted);
  ASSERT_TRUE(r.witness.has_value());
  EXPECT_LT(c.value(*r.witness).upper(), 0.0);
  EXPECT_GE(r.witness->at(0).lower(), 0.0);
  EXPECT_LE(r.witness->at(0).upper(), 1.0);
}

TEST(Prover, ReportsUndecidedWhenTheBoxBudgetIsExhausted) {
  pv::Claim c;  // true but needs many boxes: 1.0001 - x(1 - x)*4 >= 0 on [0, 1]
  c.name = "tight quadratic";
  c.variables = {"x"};
  c.domain = {Interval(0.0, 1.0)};
  c.value = [](const pv::Box& b) { return ia::enclose_decimal("1.0001") - Interval(4.0) * b[0] * (kOne - b[0]); };
  pv::Options o;
  o.max_boxes = 3;
  const pv::Result r = pv::prove(c, o);
  EXPECT_EQ(r.status, pv::Status::undecided);
  EXPECT_NE(r.why.find("budget"), std::string::npos);
  EXPECT_GT(r.remaining_count, 0u);
  o.max_boxes = 1000000;
  EXPECT_EQ(pv::prove(c, o).status, pv::Status::proved);
}

TEST(Prover, EvaluationErrorsMakeABoxUnknownNeverProved) {
  pv::Claim c;
  c.name = "throws on boxes containing 0";
  c.variables = {"x"};
  c.domain = {Interval(0.0, 1.0)};
  c.value = [](const pv::Box& b) {
    if (b[0].lower() <= 0.0) throw std::domain_error("touches 0");
    return Interval(1.0);
  };
  pv::Options o;
  o.max_depth = 40;
  const pv::Result r = pv::prove(c, o);
  EXPECT_EQ(r.status, pv::Status::undecided);
  EXPECT_GT(r.rules.errors, 0u);
  EXPECT_NE(r.why.find("touches 0"), std::string::npos) << r.why;
}

TEST(Prover, ReachesUnboundedTailsBySplittingInfiniteCoordinates) {
  pv::Claim c;
  c.name = "0.5 - x exp(-x) >= 0";
  c.variables = {"x"};
  c.domain = {Interval(0.0, std::numeric_limits<double>::infinity())};
  c.value = [](const pv::Box& b) { return Interval(0.5) - b[0] * ia::exp(-b[0]); };
  c.gradient = [](const pv::Box& b) {  // -(1 - x) exp(-x)
    return std::vector<Interval>{(b[0] - kOne) * ia::exp(-b[0])};
  };
  const pv::Result r = pv::prove(c);
  EXPECT_EQ(r.status, pv::Status::proved) << r.why;
}

TEST(Prover, JsonNamesInfiniteBoundsAsStrings) {
  const nlohmann::json j = pv::box_json({Interval(1.0, std::numeric_limits<double>::infinity())}, {"w"});
  EXPECT_EQ(j["w"][0], 1.0);
  EXPECT_EQ(j["w"][1], "inf");
}
