#pragma once
// The property machinery of the Lemma 2-5 RapidCheck suite (Zhang et
// al., Actuators 2025, 14, 231, Section 2, Lemmas 2-5).
//
// Mathematics. A lemma is checked at a generated point c as a list of
// comparisons "L(c) <= R(c)". Both sides are evaluated as outward-rounded
// enclosures [L] and [R] (lemmas/interval/interval.hpp: Boost.Interval with
// directed rounding, MPFR-backed exp/log/tanh/pow, enclosed decimal constants),
// so L(c) in [L] and R(c) in [R] whatever the rounding. The decision is
//   violated   iff lower([L]) > upper([R])   (then L(c) > R(c) is PROVED),
//   holds      iff upper([L]) <= lower([R])  (then L(c) <= R(c) is proved),
//   undecided  otherwise (the enclosures overlap: equality cases, or a side
//              too wide or infinite after overflow).
// A case fails ONLY when some comparison is violated: rounding noise can
// never raise an alarm, and a false claim is caught wherever the enclosures
// separate. A NaN bound or an exception from the interval core fails the case
// as an evaluation error (never counted as holding).
//
// A lemma type L supplies  L::Case  (with a std::string `region` naming the
// generator region it came from),  L::Claim  (the lemma as stated or a
// mutated twin, with L::Claim::id),  static rc::Gen<Case> L::cases()  and
// static std::vector<Comparison> L::compare(const Claim&, const Case&).
// The one property  check_claim<L>(claim)  is shared by the lemma and its
// twins: expect_holds<L>(stated) runs it under the global RapidCheck
// configuration (RC_PARAMS), refute<L>(twin, seed) runs it programmatically
// and returns the shrunk counterexample.
#include <gtest/gtest.h>
#include <rapidcheck.h>

#include <cstdint>
#include <exception>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

#include "lemmas/interval/interval.hpp"

namespace ftaudit::props {

namespace ia = ::ftaudit::lemmas::ia;
using Interval = ia::Interval;

/// The claim  lhs <= rhs  at one point, with both sides enclosed.
struct Comparison {
  std::string relation;  // e.g. "|v| - v tanh(v/tau) <= 0.2785 tau"
  Interval lhs;
  Interval rhs;
};

enum class Decision { holds, undecided, violated };

/// The decision of one comparison (see the header comment). Throws
/// std::domain_error when a bound is NaN.
Decision decide(const Comparison& c);
/// violated if any comparison is violated, holds if all hold, else undecided.
Decision decide_all(const std::vector<Comparison>& cs);
/// "relation: lhs in [a, b], rhs in [c, d] (violated)" with 17 digits.
std::string describe(const Comparison& c);
std::string to_string(Decision d);

/// Case counts of one run (shrink steps included), in total and per region
/// of the generator (Case::region, e.g. "x near the maximiser").
struct Tally {
  struct Counts {
    long cases = 0;
    long holds = 0;
    long undecided = 0;
  };
  long cases = 0;
  long holds = 0;
  long undecided = 0;
  long violated = 0;
  long errors = 0;
  std::map<std::string, Counts> regions;
};

/// What a run of a property leaves behind: the counts and the last failing
/// case. RapidCheck accepts a shrink exactly when it fails, so the last
/// failing case evaluated is the minimal (shrunk) counterexample.
template <class Case>
struct Witness {
  Tally tally;
  std::optional<Case> last_failure;
};

/// THE property of a lemma L, parameterised by the claim (the lemma as stated
/// or a mutated twin). Called inside a RapidCheck property.
template <class L>
void check_claim(const typename L::Claim& claim, Witness<typename L::Case>* w) {
  const typename L::Case c = *L::cases();
  ++w->tally.cases;
  std::string failure;
  try {
    const std::vector<Comparison> cs = L::compare(claim, c);
    const Decision d = decide_all(cs);
    Tally::Counts& r = w->tally.regions[c.region];
    ++r.cases;
    if (d == Decision::holds) {
      ++w->tally.holds;
      ++r.holds;
    }
    if (d == Decision::undecided) {
      ++w->tally.undecided;
      ++r.undecided;
    }
    if (d == Decision::violated) {
      ++w->tally.violated;
      failure = std::string(claim.id) + " is PROVED violated:";
      for (const Comparison& x : cs) {
        if (decide(x) == Decision::violated) failure += "\n  " + describe(x);
      }
    }
  } catch (const std::exception& e) {
    ++w->tally.errors;
    failure = std::string(claim.id) + ": enclosure evaluation error: " + e.what();
  }
  if (!failure.empty()) {
    w->last_failure = c;
    RC_FAIL(failure);
  }
}

/// The RC_PARAMS value that replays the failing case `reproduce` of the
/// property with id `id` (test suite "/" test name), on top of the current
/// configuration (its seed included).
std::string replay_params(const std::string& id, const rc::detail::Reproduce& reproduce);

/// Minimum number of successful cases each true-lemma property must run: the
/// environment variable FTAUDIT_RC_MIN_SUCCESS if set, else the compile-time
/// FTAUDIT_PROPS_MIN_SUCCESS (properties/lemmas.cmake sets it to the
/// max_success it passes in RC_PARAMS), so an RC_PARAMS that does not reach
/// the test fails it instead of silently running RapidCheck's default 100.
int required_min_success();

/// "Suite/Name" of the running GoogleTest test (RapidCheck's id convention).
std::string current_test_id();

/// A RapidCheck listener that prints nothing and records no reproduction
/// (used for the twins, whose failures are expected).
class SilentListener : public rc::detail::TestListener {
 public:
  void onTestCaseFinished(const rc::detail::CaseDescription&) override {}
  void onShrinkTried(const rc::detail::CaseDescription&, bool) override {}
  void onTestFinished(const rc::detail::TestMetadata&, const rc::detail::TestResult&) override {}
};

/// Reports a RapidCheck result of the true lemma to GoogleTest: a failure
/// carries the counterexample and the RC_PARAMS line replaying it.
/// `regions`: generator regions (substrings of Case::region) that must each
/// make up at least 1% of the cases -- the hard regions are really reached.
void report_holds(const std::string& id, const rc::detail::TestResult& result, const Tally& tally,
                  double min_proved_fraction, const std::vector<std::string>& regions);

/// Runs the property of `claim` under the global RapidCheck configuration
/// (RC_PARAMS: max_success, seed, reproduce) as the current GoogleTest test,
/// reporting to `listener`. Asserts: no case proved violated (else the failure
/// carries the counterexample and the RC_PARAMS line replaying it), at least
/// required_min_success() cases, and at least min_proved_fraction of the cases
/// proved to hold (the enclosures are tight enough for the property to bite).
template <class L>
void expect_holds_reporting_to(const typename L::Claim& claim, double min_proved_fraction,
                               rc::detail::TestListener& listener, const std::vector<std::string>& regions = {}) {
  ASSERT_TRUE(ia::outward_rounding_self_test()) << "interval arithmetic is not outward rounded";
  Witness<typename L::Case> w;
  rc::detail::TestMetadata metadata;
  metadata.id = current_test_id();
  metadata.description = claim.id;
  const rc::detail::TestResult result = rc::detail::checkProperty(
      rc::detail::toProperty([&] { check_claim<L>(claim, &w); }), metadata, rc::detail::configuration().testParams,
      listener, rc::detail::configuration().reproduce);
  report_holds(metadata.id, result, w.tally, min_proved_fraction, regions);
}

/// expect_holds_reporting_to through RapidCheck's public entry point
/// checkTestable, i.e. with the global configuration AND the global listener
/// (progress printing; a failure is also listed with its reproduce string when
/// the program exits): the way every true-lemma property runs.
template <class L>
void expect_holds(const typename L::Claim& claim, double min_proved_fraction, const std::vector<std::string>& regions) {
  ASSERT_TRUE(ia::outward_rounding_self_test()) << "interval arithmetic is not outward rounded";
  Witness<typename L::Case> w;
  rc::detail::TestMetadata metadata;
  metadata.id = current_test_id();
  metadata.description = claim.id;
  const rc::detail::TestResult result = rc::detail::checkTestable([&] { check_claim<L>(claim, &w); }, metadata);
  report_holds(metadata.id, result, w.tally, min_proved_fraction, regions);
}

/// Outcome of running a (mutated) claim's property programmatically.
template <class Case>
struct Refutation {
  bool refuted = false;         // RapidCheck found a failing case
  std::string message;          // RapidCheck's failure message (counterexample included)
  std::string replay;           // RC_PARAMS value replaying the shrunk case
  std::optional<Case> witness;  // the shrunk counterexample
  rc::detail::Reproduce reproduce;
  Tally tally;
};

/// Runs the property of `claim` with the given seed and case budget, without
/// global side effects. The same machinery as expect_holds.
template <class L>
Refutation<typename L::Case> refute(const typename L::Claim& claim, std::uint64_t seed, int max_success = 10000) {
  Witness<typename L::Case> w;
  rc::detail::TestParams params;
  params.seed = seed;
  params.maxSuccess = max_success;
  rc::detail::TestMetadata metadata;
  metadata.id = current_test_id();
  metadata.description = claim.id;
  SilentListener silent;
  const rc::detail::TestResult result = rc::detail::checkProperty(
      rc::detail::toProperty([&] { check_claim<L>(claim, &w); }), metadata, params, silent, {});
  Refutation<typename L::Case> r;
  r.tally = w.tally;
  if (result.template is<rc::detail::FailureResult>()) {
    const auto& f = result.template get<rc::detail::FailureResult>();
    std::ostringstream os;
    rc::detail::printResultMessage(result, os);
    r.refuted = true;
    r.message = os.str();
    r.reproduce = f.reproduce;
    r.replay = replay_params(metadata.id, f.reproduce);
    r.witness = w.last_failure;
  } else {
    std::ostringstream os;
    rc::detail::printResultMessage(result, os);
    r.message = os.str();
  }
  return r;
}

/// Replays `reproduce` (as RC_PARAMS="reproduce=..." would) and returns the
/// case the property fails on, if it fails.
template <class L>
std::optional<typename L::Case> replay(const typename L::Claim& claim, const rc::detail::Reproduce& reproduce) {
  Witness<typename L::Case> w;
  rc::detail::TestMetadata metadata;
  metadata.id = current_test_id();
  metadata.description = claim.id;
  SilentListener silent;
  const std::unordered_map<std::string, rc::detail::Reproduce> map{{metadata.id, reproduce}};
  const rc::detail::TestResult result = rc::detail::checkProperty(
      rc::detail::toProperty([&] { check_claim<L>(claim, &w); }), metadata, rc::detail::TestParams{}, silent, map);
  if (!result.template is<rc::detail::FailureResult>()) return std::nullopt;
  return w.last_failure;
}

/// The assertions every mutated twin must pass, for each seed: the property is
/// refuted, the shrunk witness re-evaluates to a PROVED violation of the twin,
/// the lemma as stated is not violated at the witness (the twin differs from
/// the lemma there), the witness is small by `is_small`, and the printed
/// RC_PARAMS replay reproduces the same witness.
template <class L, class Small>
void expect_twin_refuted(const typename L::Claim& twin, const typename L::Claim& stated, Small is_small,
                         const char* small_description, std::initializer_list<std::uint64_t> seeds = {1, 2, 3}) {
  for (const std::uint64_t seed : seeds) {
    SCOPED_TRACE("twin " + std::string(twin.id) + ", seed " + std::to_string(seed));
    const auto r = refute<L>(twin, seed);
    ASSERT_TRUE(r.refuted) << "the property did not refute the false claim " << twin.id << " (" << r.tally.cases
                           << " cases, " << r.tally.holds << " proved to hold, " << r.tally.undecided
                           << " undecided):\n"
                           << r.message;
    ASSERT_TRUE(r.witness.has_value());
    const auto& w = *r.witness;
    EXPECT_EQ(decide_all(L::compare(twin, w)), Decision::violated);
    EXPECT_NE(decide_all(L::compare(stated, w)), Decision::violated)
        << "the twin's counterexample also refutes the stated lemma";
    EXPECT_TRUE(is_small(w)) << "shrunk counterexample is not small (" << small_description << "):\n" << r.message;
    const auto again = replay<L>(twin, r.reproduce);
    ASSERT_TRUE(again.has_value()) << "RC_PARAMS=\"" << r.replay << "\" does not replay";
    EXPECT_EQ(rc::toString(*again), rc::toString(w));
    std::cout << "[twin] " << twin.id << " seed=" << seed << " refuted after " << r.tally.cases
              << " evaluations; shrunk counterexample " << rc::toString(w) << "\n[twin] replay with RC_PARAMS=\""
              << r.replay << "\"\n";
  }
}

}  // namespace ftaudit::props
