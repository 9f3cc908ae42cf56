// Non-template part of properties/support/property.hpp.
#include "properties/support/property.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace ftaudit::props {

Decision decide(const Comparison& c) {
  ia::checked(c.lhs);
  ia::checked(c.rhs);
  if (c.lhs.lower() > c.rhs.upper()) return Decision::violated;
  if (c.lhs.upper() <= c.rhs.lower()) return Decision::holds;
  return Decision::undecided;
}

Decision decide_all(const std::vector<Comparison>& cs) {
  bool all_hold = true;
  for (const Comparison& c : cs) {
    const Decision d = decide(c);
    if (d == Decision::violated) return Decision::violated;
    if (d != Decision::holds) all_hold = false;
  }
  return all_hold ? Decision::holds : Decision::undecided;
}

std::string to_string(Decision d) {
  switch (d) {
    case Decision::holds:
      return "holds";
    case Decision::undecided:
      return "undecided";
    case Decision::violated:
      return "violated";
  }
  return "?";
}

std::string describe(const Comparison& c) {
  std::string d;
  try {
    d = to_string(decide(c));
  } catch (const std::exception& e) {
    d = e.what();
  }
  return c.relation + ": lhs in " + ia::to_string(c.lhs) + ", rhs in " + ia::to_string(c.rhs) + " (" + d + ")";
}

std::string replay_params(const std::string& id, const rc::detail::Reproduce& reproduce) {
  rc::detail::Configuration config = rc::detail::configuration();
  config.reproduce = {{id, reproduce}};
  return rc::detail::configToMinimalString(config);
}

#ifndef FTAUDIT_PROPS_MIN_SUCCESS
#define FTAUDIT_PROPS_MIN_SUCCESS 0
#endif

int required_min_success() {
  const char* v = std::getenv("FTAUDIT_RC_MIN_SUCCESS");
  if (v == nullptr || *v == '\0') return FTAUDIT_PROPS_MIN_SUCCESS;
  char* end = nullptr;
  const long n = std::strtol(v, &end, 10);
  if (end == v || *end != '\0' || n < 0 || n > 100'000'000) {
    throw std::invalid_argument(std::string("FTAUDIT_RC_MIN_SUCCESS is not a count: ") + v);
  }
  return static_cast<int>(n);
}

std::string current_test_id() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  if (info == nullptr) return "ftaudit-properties";
  return std::string(info->test_suite_name()) + "/" + info->name();
}

void report_holds(const std::string& id, const rc::detail::TestResult& result, const Tally& tally,
                  double min_proved_fraction, const std::vector<std::string>& regions) {
  std::ostringstream os;
  rc::detail::printResultMessage(result, os);
  if (result.is<rc::detail::FailureResult>()) {
    const auto& f = result.get<rc::detail::FailureResult>();
    ADD_FAILURE() << os.str() << "\n\nReplay this case with:\n  RC_PARAMS=\"" << replay_params(id, f.reproduce)
                  << "\" <test-binary> --gtest_filter="
                  << ::testing::UnitTest::GetInstance()->current_test_info()->test_suite_name() << "."
                  << ::testing::UnitTest::GetInstance()->current_test_info()->name();
    return;
  }
  if (!result.is<rc::detail::SuccessResult>()) {
    ADD_FAILURE() << "RapidCheck did not complete: " << os.str();
    return;
  }
  const auto& s = result.get<rc::detail::SuccessResult>();
  const int required = required_min_success();
  const bool replaying = !rc::detail::configuration().reproduce.empty();
  if (!replaying) {
    EXPECT_GE(s.numSuccess, required)
        << "RapidCheck ran " << s.numSuccess << " cases but CI requires " << required
        << ": RC_PARAMS=max_success=" << required
        << " did not reach the test (set it, or FTAUDIT_RC_MIN_SUCCESS=0 for a quick local run)";
    const double proved = tally.cases > 0 ? static_cast<double>(tally.holds) / static_cast<double>(tally.cases) : 0.0;
    EXPECT_GE(proved, min_proved_fraction)
        << "too few cases were proved to hold: the enclosures are too wide for the property "
           "to be able to fail";
  }
  EXPECT_EQ(tally.errors, 0);
  std::cout << "[property] " << id << ": " << s.numSuccess << " cases passed; proved to hold " << tally.holds
            << ", undecided (enclosures overlap) " << tally.undecided << ", proved violated " << tally.violated
            << "; seed " << rc::detail::configuration().testParams.seed << "\n";
  for (const std::string& want : regions) {
    Tally::Counts n;
    for (const auto& [name, counts] : tally.regions) {
      if (name.find(want) == std::string::npos) continue;
      n.cases += counts.cases;
      n.holds += counts.holds;
      n.undecided += counts.undecided;
    }
    std::cout << "[property]   region \"" << want << "\": " << n.cases << " cases, proved " << n.holds << ", undecided "
              << n.undecided << "\n";
    if (!replaying) {
      EXPECT_GE(100 * n.cases, tally.cases)
          << "the generator region \"" << want << "\" got only " << n.cases << " of " << tally.cases << " cases (< 1%)";
    }
  }
}

}  // namespace ftaudit::props
