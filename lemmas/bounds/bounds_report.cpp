// `ftaudit bounds` report; see bounds_report.hpp.
#include "lemmas/bounds/bounds_report.hpp"

#include <mpfr.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "lemmas/bounds/interval_ops.hpp"
#include "lemmas/bounds/lemma1.hpp"
#include "lemmas/bounds/theorem1.hpp"
#include "lemmas/bounds/theorem2.hpp"
#include "src/core/error.hpp"
#include "src/core/text.hpp"

namespace ftaudit::lemmas::bounds {
namespace {

using ia::Interval;
using nlohmann::json;

json iv(const Interval& x, const std::string& what) {
  if (!std::isfinite(x.lower()) || !std::isfinite(x.upper())) {
    throw CommandFailed("bounds: non-finite enclosure of " + what + ": " + ia::to_string(x));
  }
  return json::array({x.lower(), x.upper()});
}

std::string example_name(const BoundInputs& in) {
  return sim::to_string(in.scenario.example);
}

struct EntryBuilder {
  const BoundInputs& in;
  json entries = json::array();

  json& add(const std::string& id, const std::string& form, const std::string* theta, const Interval& x,
            const std::string& quantity, const std::string& equation) {
    json e;
    e["id"] = id;
    e["example"] = example_name(in);
    e["n"] = in.n;
    e["form"] = form;
    e["theta"] = theta ? json(std::stod(*theta)) : json(nullptr);
    e["enclosure"] = iv(x, id);
    e["quantity"] = quantity;
    e["equation"] = equation;
    entries.push_back(std::move(e));
    return entries.back();
  }
};

std::string relation(const Interval& printed, const Interval& corrected) {
  if (printed.upper() < corrected.lower()) return "printed_lower";
  if (printed.lower() > corrected.upper()) return "printed_higher";
  return "overlap";
}

json constants_json(const Lemma1Constants<Interval>& c, const std::string& what) {
  return {{"gamma1", iv(c.gamma1, what + ".gamma1")},
          {"gamma2", iv(c.gamma2, what + ".gamma2")},
          {"alpha", iv(c.alpha, what + ".alpha")},
          {"beta", iv(c.beta, what + ".beta")}};
}

json observer_params_json(const ObserverParams<Interval>& p) {
  return {{"observer.kd", iv(p.kd, "kd")},
          {"observer.c1", iv(p.c1, "c1")},
          {"observer.c2", iv(p.c2, "c2")},
          {"observer.iota", iv(p.iota, "iota")},
          {"observer.varsigma", iv(p.varsigma, "varsigma")},
          {"D1", iv(p.D1, "D1")},
          {"bounds.young_eps", iv(p.eps, "eps")}};
}

json controller_params_json(const ControllerParams<Interval>& p) {
  const bool two = p.n == 2;
  json j = {{"n", p.n},
            {"control.r", p.r},
            {"control.k11", iv(p.k1[0], "k11")},
            {"control.k21", iv(p.k1[1], "k21")},
            {"control.k12", iv(p.k2[0], "k12")},
            {"control.k22", iv(p.k2[1], "k22")},
            {"control.v", iv(p.v, "v")},
            {"control.w", iv(p.w, "w")},
            {two ? "barrier.ka2" : "ka_n", iv(p.ka_n, "ka_n")},
            {two ? "barrier.kb2" : "kb_n", iv(p.kb_n, "kb_n")},
            {"g2_max", iv(p.gn_max, "g2max")},
            {"trigger.kappa", iv(p.kappa, "kappa")},
            {"h_bound", iv(p.h, "h")},
            {"bounds.barrier_frac", iv(p.barrier_frac, "barrier_frac")},
            {"dtilde_bound", iv(p.dtilde_bound, "dtilde_bound")}};
  if (!two) {
    json k1 = json::array(), k2 = json::array();
    for (const auto& k : p.k1) k1.push_back(iv(k, "k_i1"));
    for (const auto& k : p.k2) k2.push_back(iv(k, "k_i2"));
    j["k_i1"] = k1;
    j["k_i2"] = k2;
    j["steps_beyond_2"] =
        "step i >= 3 uses control.k{i}1, k{i}2 when set (i <= 6), else k21, k22; ka_n, kb_n: barrier.ka{n}, "
        "kb{n} when set (n <= 6), else ka2, kb2; g_nM of the example's g_2";
  }
  return j;
}

constexpr const char* kT1Erratum =
    "eq. 24 prints k_d c1 in the second term; Lemma 1 with gamma2 = 2^((1+varsigma)/2) k_d c2 "
    "gives k_d c2. Moreover the printed gains are the full ones, although the |dt| D1 term of "
    "eq. 23 can only be absorbed into a constant vartheta by spending part of a gain (Lemma 2): "
    "the corrected form uses (1 - eps) of each gain.";
constexpr const char* kXi1Erratum =
    "eq. 25 leaves vartheta undefined and keeps the full gains (see theorem1_T1); evaluated here "
    "at the corrected vartheta. '2 zeta + 1' in the second exponent is read as 2/(varsigma + 1).";
constexpr const char* kT2Erratum =
    "eq. 68 pairs gamma2 with (1 - v) and gamma1 with (w - 1); Lemma 1 pairs each gain with its "
    "own exponent: T = 2/(gamma1 theta (1 - v)) + 2/(gamma2 theta (w - 1)). Eq. 65 prints "
    "B = min{k_i1} (should be min{k_i2}); eq. 66 omits the factors (2r)^((v+1)/2), "
    "(2r)^((w+1)/2) of Lemma 4 and n^((1-w)/2) of Lemma 3.";
constexpr const char* kXi2Erratum =
    "eq. 67 with the printed constants (A = B = min{k_i1}, no Lemma 3/4 factors) and the "
    "printed rho, which drops the Omega_n e_n^(2r-1) dt term of eq. 57 after T1 although dt "
    "only reaches Theorem 1's residual set.";
constexpr const char* kRhoNote =
    "Omega_n = 1/(k_n^2r - e_n^2r) is unbounded on the constraint set |e_n| < k_n, so rho "
    "(eq. 59) is bounded here over |e_n| <= barrier_frac k_n only.";

Interval theta_of(const std::string& t) {
  return ia::enclose_decimal(t);
}

}  // namespace

const std::vector<std::string>& report_thetas() {
  static const std::vector<std::string> t = {"0.25", "0.5", "0.75", "0.9"};
  return t;
}

const std::vector<std::string>& tradeoff_thetas() {
  static const std::vector<std::string> t = {"0.05", "0.1",  "0.15", "0.2",  "0.25", "0.3",  "0.35",
                                             "0.4",  "0.45", "0.5",  "0.55", "0.6",  "0.65", "0.7",
                                             "0.75", "0.8",  "0.85", "0.9",  "0.95", "0.99"};
  return t;
}

json bounds_report(const BoundInputs& in) {
  EntryBuilder b{in};
  RateEnclosure rate;
  const Interval D1 = observer_D1(in, &rate);
  const ObserverParams<Interval> op = observer_params(in, D1);
  const json op_json = observer_params_json(op);

  // ---- Lemma 1, stand-alone instance (lemma1.* keys) ----
  const Lemma1Constants<Interval> l1 = lemma1_params(in);
  const Interval l1_vt = param(in, "lemma1.vartheta");
  const json l1_params = constants_json(l1, "lemma1");
  for (const char* form : {"printed", "corrected"}) {
    auto& e = b.add("lemma1", form, nullptr, lemma1_T(l1), "T_max (s)", "4");
    e["parameters"] = l1_params;
    e["note"] = "Lemma 1 is printed correctly: both forms coincide.";
  }
  for (const auto& th : report_thetas()) {
    const Interval t = theta_of(th);
    for (const char* form : {"printed", "corrected"}) {
      auto& e = b.add("lemma1_practical", form, &th, lemma1_practical_T(l1, t), "T_max (s)", "6");
      e["parameters"] = l1_params;
      e["parameters"]["lemma1.vartheta"] = iv(l1_vt, "vartheta");
      auto& x =
          b.add("lemma1_practical_Xi", form, &th, lemma1_residual_level(l1, l1_vt, t), "V* of Xi = {V <= V*}", "7");
      x["parameters"] = b.entries[b.entries.size() - 2]["parameters"];
    }
  }

  // ---- Theorem 1 ----
  {
    auto& e =
        b.add("theorem1_D1", "derived", nullptr, D1, "D1 = sup |d'(t)| seen by the observer", "Assumption 2 (15)");
    e["parameters"] = {{"horizon_s", disturbance_spec(in).horizon},
                       {"min_cell_s", rate.step},
                       {"evaluations", rate.nodes},
                       {"t_argmax_s", rate.t_argmax},
                       {"curvature_bound", rate.curvature_bound},
                       {"scaled_by_1_over_J", in.scenario.example == sim::Example::robot_arm}};
  }
  const Interval vt = theorem1_vartheta(op);
  {
    auto& e = b.add("theorem1_vartheta", "derived", nullptr, vt,
                    "vartheta = min{Y(iota+1, eps kd c1), Y(varsigma+1, eps kd c2)}", "23 (Young, Lemma 2)");
    e["parameters"] = op_json;
  }
  const auto c1p = theorem1_constants(op, Form::printed);
  const auto c1c = theorem1_constants(op, Form::corrected);
  std::vector<Interval> dtilde_bounds;
  for (const auto& th : report_thetas()) {
    const Interval t = theta_of(th);
    const Interval Tp = theorem1_T1(op, t, Form::printed), Tc = theorem1_T1(op, t, Form::corrected);
    auto& p = b.add("theorem1_T1", "printed", &th, Tp, "T1 (s)", "24");
    p["parameters"] = op_json;
    p["constants"] = constants_json(c1p, "theorem1");
    p["erratum"] = kT1Erratum;
    auto& c = b.add("theorem1_T1", "corrected", &th, Tc, "T1 (s)", "24");
    c["parameters"] = op_json;
    c["constants"] = constants_json(c1c, "theorem1");
    c["constants"]["vartheta"] = iv(vt, "vartheta");
    c["relation_to_printed"] = relation(Tp, Tc);

    const Interval Vp = theorem1_residual_level(op, t, Form::printed);
    const Interval Vc = theorem1_residual_level(op, t, Form::corrected);
    auto& rp = b.add("theorem1_residual", "printed", &th, Vp, "V_d* of {V_d <= V_d*}", "25");
    rp["parameters"] = op_json;
    rp["erratum"] = kXi1Erratum;
    auto& rc = b.add("theorem1_residual", "corrected", &th, Vc, "V_d* of {V_d <= V_d*}", "25");
    rc["parameters"] = op_json;
    rc["relation_to_printed"] = relation(Vp, Vc);
    for (const char* form : {"printed", "corrected"}) {
      const Form f = std::string(form) == "printed" ? Form::printed : Form::corrected;
      const Interval db = theorem1_error_bound(op, t, f);
      auto& d = b.add("theorem1_error_bound", form, &th, db, "|dt| <= sqrt(2 V_d*)", "25");
      d["parameters"] = op_json;
      if (f == Form::corrected) dtilde_bounds.push_back(db);
    }
  }

  // ---- Theorem 2 ----
  const Interval zero(0.0);
  for (std::size_t i = 0; i < report_thetas().size(); ++i) {
    const std::string& th = report_thetas()[i];
    const Interval t = theta_of(th);
    const ControllerParams<Interval> cp = controller_params(in, dtilde_bounds[i]);
    ControllerParams<Interval> cp_printed = cp;
    cp_printed.dtilde_bound = zero;
    const json cp_json = controller_params_json(cp);
    const json cpp_json = controller_params_json(cp_printed);
    const Interval rho_p = theorem2_rho(cp_printed, Form::printed);
    const Interval rho_c = theorem2_rho(cp, Form::corrected);
    auto& rp = b.add("theorem2_rho", "printed", &th, rho_p, "rho >= Omega_n g_n (0.2785 kappa + h^2/2)", "59");
    rp["parameters"] = cpp_json;
    rp["note"] = kRhoNote;
    auto& rc = b.add("theorem2_rho", "corrected", &th, rho_c, "rho incl. Omega_n |e_n|^(2r-1) |dt| after T1", "57, 59");
    rc["parameters"] = cp_json;
    rc["note"] = kRhoNote;
    rc["relation_to_printed"] = relation(rho_p, rho_c);

    const Interval Tp = theorem2_T(cp_printed, t, Form::printed);
    const Interval Tc = theorem2_T(cp, t, Form::corrected);
    auto& p = b.add("theorem2_T", "printed", &th, Tp, "T (s)", "68");
    p["parameters"] = cpp_json;
    p["constants"] = constants_json(theorem2_constants(cp_printed, Form::printed), "theorem2");
    p["erratum"] = kT2Erratum;
    auto& c = b.add("theorem2_T", "corrected", &th, Tc, "T (s)", "68");
    c["parameters"] = cp_json;
    c["constants"] = constants_json(theorem2_constants(cp, Form::corrected), "theorem2");
    c["relation_to_printed"] = relation(Tp, Tc);

    const Interval T1c = theorem1_T1(op, t, Form::corrected);
    auto& tt =
        b.add("theorem2_T_total", "corrected", &th, T1c + Tc, "T1 + T (s): eq. 60 holds only after T1", "24, 68");
    tt["parameters"] = cp_json;

    const Interval Xp = theorem2_residual_level(cp_printed, t, Form::printed);
    const Interval Xc = theorem2_residual_level(cp, t, Form::corrected);
    auto& xp = b.add("theorem2_Xi", "printed", &th, Xp, "V* of Xi = {V <= V*}", "67");
    xp["parameters"] = cpp_json;
    xp["erratum"] = kXi2Erratum;
    auto& xc = b.add("theorem2_Xi", "corrected", &th, Xc, "V* of Xi = {V <= V*}", "67");
    xc["parameters"] = cp_json;
    xc["relation_to_printed"] = relation(Xp, Xc);
    const Interval k1 = boost::numeric::min(param(in, "barrier.ka1"), param(in, "barrier.kb1"));
    for (const char* form : {"printed", "corrected"}) {
      const Interval lvl = std::string(form) == "printed" ? Xp : Xc;
      auto& eb = b.add("theorem2_e1_bound", form, &th, theorem2_error_bound(k1, cp.r, lvl),
                       "|e1| <= k1 (1 - exp(-2r V*))^(1/2r) on Xi", "67");
      eb["parameters"] = {{"k1", iv(k1, "k1")}, {"control.r", cp.r}};
    }
  }

  // ---- trade-off table (corrected forms) ----
  json tradeoff = json::array();
  for (const auto& th : tradeoff_thetas()) {
    const Interval t = theta_of(th);
    const Interval T1 = theorem1_T1(op, t, Form::corrected);
    const Interval V1 = theorem1_residual_level(op, t, Form::corrected);
    const Interval d1 = theorem1_error_bound(op, t, Form::corrected);
    const ControllerParams<Interval> cp = controller_params(in, d1);
    const Interval T2 = theorem2_T(cp, t, Form::corrected);
    const Interval X2 = theorem2_residual_level(cp, t, Form::corrected);
    const Interval k1 = boost::numeric::min(param(in, "barrier.ka1"), param(in, "barrier.kb1"));
    tradeoff.push_back({{"example", example_name(in)},
                        {"n", in.n},
                        {"form", "corrected"},
                        {"theta", std::stod(th)},
                        {"theorem1_T1", iv(T1, "T1")},
                        {"theorem1_residual", iv(V1, "V1")},
                        {"theorem1_error_bound", iv(d1, "d1")},
                        {"theorem2_T", iv(T2, "T2")},
                        {"theorem2_T_total", iv(T1 + T2, "Ttot")},
                        {"theorem2_Xi", iv(X2, "X2")},
                        {"theorem2_e1_bound", iv(theorem2_error_bound(k1, cp.r, X2), "e1b")}});
  }

  json out;
  out["example"] = example_name(in);
  out["n"] = in.n;
  out["entries"] = std::move(b.entries);
  out["tradeoff"] = std::move(tradeoff);
  out["vartheta_below_one"] = vt.upper() < 1.0;  // Lemma 1 asks 0 < vartheta < 1
  return out;
}

namespace {

std::string verdict_below(const Interval& printed, const Interval& corrected) {  // eq. 68: printed T too small
  if (printed.upper() < corrected.lower()) return "unsound";
  if (printed.lower() > corrected.upper()) return "conservative";
  return "undecided";
}

std::string verdict_above(const Interval& printed, const Interval& corrected) {  // eq. 66: printed gain too large
  if (printed.lower() > corrected.upper()) return "unsound";
  if (printed.upper() < corrected.lower()) return "conservative";
  return "undecided";
}

// x rounded toward -inf (down) or +inf (up) to `digits` significant decimal digits (MPFR, exact).
std::string outward(double x, bool up, int digits = 10) {
  mpfr_t t;
  mpfr_init2(t, 53);
  mpfr_set_d(t, x, MPFR_RNDN);  // exact: 53 bits
  char buf[64];
  mpfr_snprintf(buf, sizeof buf, up ? "%.*RUg" : "%.*RDg", digits, t);
  mpfr_clear(t);
  return buf;
}

std::string md_iv(const json& e) {
  std::string out(1, '[');  // (appends: GCC 12's -Wrestrict misfires on "[" + std::string)
  out.append(outward(e[0].get<double>(), false));
  out.append(", ");
  out.append(outward(e[1].get<double>(), true));
  out.push_back(']');
  return out;
}

}  // namespace

json n_table(const BoundInputs& base, Theorem2Mutation m) {
  const std::string th = "0.5";
  const Interval t = theta_of(th);
  const Interval zero(0.0);
  json rows = json::array(), first = json::array();
  for (int r : {1, 2}) {
    BoundInputs in = base;
    in.scenario.control.r = r;
    for (int n = kMinBoundsOrder; n <= kMaxBoundsOrder; ++n) {
      in.n = n;
      const ControllerParams<Interval> cp = controller_params(in, zero);
      const auto cpr = theorem2_constants(cp, Form::printed);
      const auto cco = theorem2_constants(cp, Form::corrected, m);
      const Interval Tp = theorem2_T(cp, t, Form::printed);
      const Interval Tc = theorem2_T(cp, t, Form::corrected, m);
      rows.push_back({{"example", example_name(in)},
                      {"r", r},
                      {"n", n},
                      {"theta", std::stod(th)},
                      {"gamma1_printed", iv(cpr.gamma1, "gamma1p")},
                      {"gamma1_corrected", iv(cco.gamma1, "gamma1c")},
                      {"gamma2_printed", iv(cpr.gamma2, "gamma2p")},
                      {"gamma2_corrected", iv(cco.gamma2, "gamma2c")},
                      {"eq66", verdict_above(cpr.gamma2, cco.gamma2)},
                      {"T_printed", iv(Tp, "Tp")},
                      {"T_corrected", iv(Tc, "Tc")},
                      {"eq68", verdict_below(Tp, Tc)}});
    }
    // The scan: at n >= 16 every step beyond 2 carries k21, k22 (no scenario key beyond step 6),
    // so the parameters of n = 16 with p.n = N are those of order N.
    in.n = kMaxBoundsOrder;
    ControllerParams<Interval> cp = controller_params(in, zero);
    json f = {{"r", r}, {"eq66", nullptr}, {"eq68", nullptr}, {"scan_max", kFirstUnsoundScan}};
    for (int n = kMinBoundsOrder; n <= kFirstUnsoundScan && (f["eq66"].is_null() || f["eq68"].is_null()); ++n) {
      if (n <= kMaxBoundsOrder) {
        in.n = n;
        cp = controller_params(in, zero);
      } else {
        cp.n = n;
      }
      if (f["eq66"].is_null() && verdict_above(theorem2_constants(cp, Form::printed).gamma2,
                                               theorem2_constants(cp, Form::corrected, m).gamma2) == "unsound") {
        f["eq66"] = n;
      }
      if (f["eq68"].is_null() &&
          verdict_below(theorem2_T(cp, t, Form::printed), theorem2_T(cp, t, Form::corrected, m)) == "unsound") {
        f["eq68"] = n;
      }
    }
    first.push_back(f);
  }
  return {{"example", example_name(base)}, {"theta", std::stod(th)}, {"rows", rows}, {"first_unsound", first}};
}

std::string format_n_table_md(const json& table) {
  std::ostringstream os;
  os << "| r | n | γ₂ printed (eq. 66) | γ₂ corrected | eq. 66 | T printed (eq. 68, s) | T corrected (s) | eq. 68 |\n";
  os << "|---|---|---|---|---|---|---|---|\n";
  for (const auto& row : table.at("rows")) {
    os << "| " << row.at("r").get<int>() << " | " << row.at("n").get<int>() << " | " << md_iv(row.at("gamma2_printed"))
       << " | " << md_iv(row.at("gamma2_corrected")) << " | " << row.at("eq66").get<std::string>() << " | "
       << md_iv(row.at("T_printed")) << " | " << md_iv(row.at("T_corrected")) << " | "
       << row.at("eq68").get<std::string>() << " |\n";
  }
  os << "\n";
  for (const auto& f : table.at("first_unsound")) {
    auto say = [&](const char* k) {
      return f.at(k).is_null() ? "none up to n = " + std::to_string(f.at("scan_max").get<int>())
                               : "n = " + std::to_string(f.at(k).get<int>());
    };
    os << "- r = " << f.at("r").get<int>() << ": printed eq. 66 first rigorously unsound at " << say("eq66")
       << "; printed eq. 68 first rigorously below the corrected T at " << say("eq68") << ".\n";
  }
  return os.str();
}

const json& find_entry(const json& report, const std::string& id, const std::string& form, const std::string& theta) {
  for (const auto& e : report.at("entries")) {
    if (e.at("id") != id || e.at("form") != form) continue;
    if (theta.empty() ? e.at("theta").is_null()
                      : (!e.at("theta").is_null() && e.at("theta").get<double>() == std::stod(theta))) {
      return e;
    }
  }
  throw std::out_of_range("no entry " + id + "/" + form + "/" + theta);
}

std::string format_report(const json& report) {
  std::ostringstream os;
  os << "example " << report.at("example").get<std::string>() << "\n";
  char buf[256];
  for (const auto& e : report.at("entries")) {
    const std::string th = e.at("theta").is_null() ? "-" : e.at("theta").dump();
    std::snprintf(buf, sizeof buf, "  %-22s %-9s theta=%-5s [%.10g, %.10g]  %s\n",
                  e.at("id").get<std::string>().c_str(), e.at("form").get<std::string>().c_str(), th.c_str(),
                  e.at("enclosure")[0].get<double>(), e.at("enclosure")[1].get<double>(),
                  e.at("quantity").get<std::string>().c_str());
    os << buf;
  }
  return os.str();
}

std::string format_tradeoff_tsv(const std::vector<json>& reports) {
  std::ostringstream os;
  const char* cols[] = {"theorem1_T1",      "theorem1_residual", "theorem1_error_bound", "theorem2_T",
                        "theorem2_T_total", "theorem2_Xi",       "theorem2_e1_bound"};
  os << "example\ttheta";
  for (const char* c : cols) os << '\t' << c << "_lo\t" << c << "_hi";
  os << '\n';
  for (const auto& r : reports) {
    for (const auto& row : r.at("tradeoff")) {
      os << row.at("example").get<std::string>() << '\t' << row.at("theta").dump();
      for (const char* c : cols) {
        for (std::size_t k = 0; k < 2; ++k) os << '\t' << format_17g(row.at(c)[k].get<double>());
      }
      os << '\n';
    }
  }
  return os.str();
}

}  // namespace ftaudit::lemmas::bounds
