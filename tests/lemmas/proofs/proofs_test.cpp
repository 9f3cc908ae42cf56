// Tests of lemmas/proofs: every lemma as stated is proved, every mutated twin
// is refuted with a witness that really violates it, Lemma 5's sharp constant
// is enclosed to 1e-12 and agrees with a 256-bit MPFR computation, and the
// hand-derived derivatives agree with finite differences.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <iostream>
#include <map>
#include <random>
#include <sstream>

#include "lemmas/interval/mpfr_ref.hpp"
#include "lemmas/proofs/catalogue.hpp"
#include "lemmas/proofs/lemma5.hpp"
#include "lemmas/proofs/lemmas_cli.hpp"
#include "src/core/error.hpp"

namespace ia = ftaudit::lemmas::ia;
namespace pf = ftaudit::lemmas::proofs;
namespace pv = ftaudit::lemmas::prover;
namespace ref = ftaudit::lemmas::ref;
using ia::Interval;

TEST(LemmaProofs, EveryLemmaAsStatedIsProved) {
  int lemmas = 0;
  for (const pf::EntrySpec& s : pf::catalogue()) {
    if (!s.twin_of.empty()) continue;
    ++lemmas;
    const pf::EntryResult r = pf::run_entry(s, {});
    EXPECT_EQ(r.status, pv::Status::proved) << s.id << ": " << pf::to_json(s, r).dump();
    EXPECT_GT(r.boxes, 0u);
  }
  EXPECT_EQ(lemmas, 4);
}

TEST(LemmaProofs, AllFourProofsTogetherTakeAtMostTenSeconds) {
  double total = 0.0;
  for (const pf::EntrySpec& s : pf::catalogue()) {
    if (s.twin_of.empty()) total += pf::run_entry(s, {}).time_s;
  }
  EXPECT_LE(total, 10.0);
}

TEST(LemmaProofs, EveryMutatedTwinIsRefutedWithAWitnessThatViolatesIt) {
  std::map<std::string, int> twins_per_lemma;
  for (const pf::EntrySpec& s : pf::catalogue()) {
    if (s.twin_of.empty()) continue;
    ++twins_per_lemma[s.twin_of];
    EXPECT_EQ(s.expected, pv::Status::refuted);
    const pf::EntryResult r = pf::run_entry(s, {});
    ASSERT_EQ(r.status, pv::Status::refuted) << s.id;
    bool found = false;
    for (std::size_t i = 0; i < r.parts.size(); ++i) {
      if (r.parts[i].status != pv::Status::refuted) continue;
      found = true;
      const pv::Box& w = *r.parts[i].witness;
      const pv::Claim& c = s.parts[i].claim;
      ASSERT_EQ(w.size(), c.domain.size());
      for (std::size_t k = 0; k < w.size(); ++k) {  // inside the domain
        EXPECT_GE(w[k].lower(), c.domain[k].lower()) << s.id;
        EXPECT_LE(w[k].upper(), c.domain[k].upper()) << s.id;
      }
      EXPECT_LT(c.value(w).upper(), 0.0) << s.id << " witness does not violate the claim";
      const nlohmann::json j = pf::to_json(s, r);
      ASSERT_TRUE(j["parts"][i].contains("witness_in_statement")) << s.id;
      if (j["parts"][i]["witness_in_statement"].contains("violated_in_statement")) {
        EXPECT_TRUE(j["parts"][i]["witness_in_statement"]["violated_in_statement"].get<bool>()) << s.id;
      }
    }
    EXPECT_TRUE(found) << s.id;
  }
  for (const char* id : {"lemma2", "lemma3", "lemma4", "lemma5"}) {
    EXPECT_GE(twins_per_lemma[id], 2) << id << " needs at least two mutated twins";
  }
}

TEST(LemmaProofs, IdsAreUniqueAndNamedAfterTheirLemma) {
  std::map<std::string, int> seen;
  for (const pf::EntrySpec& s : pf::catalogue()) {
    EXPECT_EQ(++seen[s.id], 1) << s.id;
    if (!s.twin_of.empty()) {
      EXPECT_EQ(s.id.rfind(s.twin_of + "_twin_", 0), 0u) << s.id;
    }
  }
}

namespace {
/// 256-bit root of u - 1 - e^(-u) by Newton's method; returns u* - 1.
ref::Real sharp_reference() {
  ref::Real u(1.25), e, f, d;
  for (int i = 0; i < 20; ++i) {
    mpfr_neg(e.get(), u.get(), MPFR_RNDN);
    mpfr_exp(e.get(), e.get(), MPFR_RNDN);  // e^(-u)
    mpfr_sub_ui(f.get(), u.get(), 1, MPFR_RNDN);
    mpfr_sub(f.get(), f.get(), e.get(), MPFR_RNDN);  // phi
    mpfr_add_ui(d.get(), e.get(), 1, MPFR_RNDN);     // phi'
    mpfr_div(f.get(), f.get(), d.get(), MPFR_RNDN);
    mpfr_sub(u.get(), u.get(), f.get(), MPFR_RNDN);
  }
  mpfr_sub_ui(u.get(), u.get(), 1, MPFR_RNDN);
  return u;
}
}  // namespace

TEST(LemmaProofs, Lemma5SharpConstantIsEnclosedToWidth1em12AndBelow0_2785) {
  const pf::SharpConstant sc = pf::lemma5_sharp_constant();
  EXPECT_TRUE(sc.certified);
  EXPECT_LE(sc.value.upper() - sc.value.lower(), 1e-12);
  EXPECT_TRUE(ref::contains(sc.value, sharp_reference()))
      << ia::to_string(sc.value) << " vs " << sharp_reference().str();
  EXPECT_LT(sc.value.upper(), ia::enclose_decimal("0.2785").lower());
  EXPECT_GT(sc.value.lower(), ia::enclose_decimal("0.2784").upper());
  // The maximiser is where h' changes sign.
  EXPECT_GT(pf::lemma5_dh(Interval(sc.maximiser.lower() - 1e-9)).lower(), 0.0);
  EXPECT_LT(pf::lemma5_dh(Interval(sc.maximiser.upper() + 1e-9)).upper(), 0.0);
}

TEST(LemmaProofs, Lemma5TwinJustBelowTheSharpConstantIsRefutedAtTheMaximiser) {
  for (const pf::EntrySpec& s : pf::catalogue()) {
    if (s.id != "lemma5_twin_sharp_minus_1e-10") continue;
    const pf::EntryResult r = pf::run_entry(s, {});
    ASSERT_EQ(r.status, pv::Status::refuted);
    const double x = r.parts[0].witness->at(0).lower();
    EXPECT_LT(std::abs(x - pf::lemma5_sharp_constant().maximiser.lower()), 1e-4);
    return;
  }
  FAIL() << "twin missing";
}

TEST(LemmaProofs, HandDerivedGradientsAgreeWithFiniteDifferences) {
  std::mt19937_64 g(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int checked = 0;
  for (const pf::EntrySpec& s : pf::catalogue()) {
    for (const pf::Part& p : s.parts) {
      if (!p.claim.gradient) continue;
      for (int trial = 0; trial < 200; ++trial) {
        pv::Box pt;
        for (const Interval& d : p.claim.domain) {
          const double lo = d.lower();
          const double hi = std::isfinite(d.upper()) ? d.upper() : lo + 10.0;
          pt.emplace_back(lo + (hi - lo) * (0.05 + 0.9 * u(g)));
        }
        const std::vector<Interval> grad = p.claim.gradient(pt);
        for (std::size_t k = 0; k < pt.size(); ++k) {
          if (!std::isfinite(grad[k].lower()) || !std::isfinite(grad[k].upper())) continue;
          const double x = pt[k].lower(), h = 1e-6 * std::max(1.0, std::abs(x));
          pv::Box a = pt, b = pt;
          a[k] = Interval(x - h);
          b[k] = Interval(x + h);
          const double fd = (median(p.claim.value(b)) - median(p.claim.value(a))) / (2 * h);
          const double gm = median(grad[k]);
          EXPECT_NEAR(fd, gm, 1e-4 * std::max(1.0, std::abs(gm)))
              << s.id << " / " << p.name << " d/d" << p.claim.variables[k];
          ++checked;
        }
      }
    }
  }
  EXPECT_GT(checked, 1000);
}

namespace {
/// Runs `ftaudit lemmas args...` through CLI11 and captures stdout.
std::string run_cli(std::vector<std::string> args) {
  CLI::App app;
  ftaudit::lemmas::register_lemmas_cli(app);
  args.insert(args.begin(), "lemmas");
  std::vector<const char*> argv{"ftaudit"};
  std::vector<std::string> rev(args.rbegin(), args.rend());
  std::ostringstream out;
  auto* old = std::cout.rdbuf(out.rdbuf());
  try {
    app.parse(std::move(rev));
  } catch (...) {
    std::cout.rdbuf(old);
    throw;
  }
  std::cout.rdbuf(old);
  return out.str();
}
}  // namespace

TEST(LemmasCli, JsonReportsEveryEntryWithStatusDomainBoxesTimeAndTheSharpConstant) {
  const nlohmann::json j = nlohmann::json::parse(run_cli({"--json"}));
  EXPECT_TRUE(j["all_as_expected"].get<bool>());
  EXPECT_TRUE(j.contains("provenance"));
  std::map<std::string, nlohmann::json> by_id;
  for (const auto& e : j["entries"]) {
    for (const char* k : {"id", "status", "domain", "boxes", "time_s"}) EXPECT_TRUE(e.contains(k)) << k;
    by_id[e["id"].get<std::string>()] = e;
  }
  for (const char* id : {"lemma2", "lemma3", "lemma4", "lemma5"}) {
    ASSERT_TRUE(by_id.count(id)) << id;
    EXPECT_EQ(by_id[id]["status"], "proved") << id;
  }
  const auto& sc = by_id["lemma5"]["sharp_constant"];
  ASSERT_EQ(sc.size(), 2u);
  EXPECT_LE(sc[1].get<double>() - sc[0].get<double>(), 1e-12);
  EXPECT_TRUE(by_id["lemma5"]["constant_0.2785_exceeds_sharp"].get<bool>());
  EXPECT_EQ(by_id["lemma5_twin_0.2784"]["status"], "refuted");
}

TEST(LemmasCli, OutputIsByteIdenticalAcrossRunsApartFromTimes) {
  auto strip = [](nlohmann::json j) {
    j.erase("total_time_s");
    for (auto& e : j["entries"]) {
      e.erase("time_s");
      for (auto& p : e["parts"]) p.erase("time_s");
    }
    return j.dump();
  };
  EXPECT_EQ(strip(nlohmann::json::parse(run_cli({"--json"}))), strip(nlohmann::json::parse(run_cli({"--json"}))));
}

TEST(LemmasCli, BadOptionsAreInvalidParameterBeforeAnyWork) {
  EXPECT_THROW(run_cli({"--only", "lemma9"}), ftaudit::InvalidParameter);
  EXPECT_THROW(run_cli({"--max-boxes", "0"}), ftaudit::InvalidParameter);
}

TEST(LemmasCli, AStarvedBudgetIsReportedAsUndecidedAndFailsTheCommand) {
  EXPECT_THROW(run_cli({"--only", "lemma5", "--max-boxes", "2"}), ftaudit::CommandFailed);
}
