#pragma once
// Verdicts of Theorem 2's claims over a sweep, each with its evidence.
//
// 1. Constraint satisfaction (Theorem 2, part 1; BLF eq. 28): a sample violates
//    a barrier when its minimum margin min_t min(k_b - e_i, e_i + k_a) is <= 0
//    (metrics margin_e1, margin_e2). Verdict satisfied | violated | inconclusive
//    (solver failures and no violation).
// 2. Fixed-time independence (Lemma 1 / Theorem 1's T1, Theorem 2's T, eq. 68):
//    settling time T_s against the size s of the initial error. A trend is fitted
//    on log T_s = a + p log s (least squares); p is the elasticity of the
//    settling time. Fixed-time convergence means T_s saturates: on the top
//    decades of s, p -> 0 (T_s <= T_bound for every s); a finite-time law has
//    T_s ~ s^(1 - iota), i.e. p -> 1 - iota. Verdict independent iff the
//    elasticity on the largest `top_decades` decades is below `max_elasticity`
//    and (when a bound is given) sup T_s <= T_bound.
// 3. Minimum inter-event time (eq. 70: t* >= (rho|u| + h) / varpi_bar >= h /
//    varpi_bar, varpi_bar = sup |d varpi / dt|): per run, the measured minimum
//    inter-event time against h / varpi_bar with varpi_bar estimated from the
//    same run. Under sampled monitoring every inter-event time is a multiple of
//    T_s, so the bound is trivial and the verdict says so.
// 4. Zeno-like accumulation: a run is flagged when more than `max_events` events
//    fall in a window of length `window_s`, or the inter-event times shrink
//    geometrically (k consecutive ratios below `ratio`), or the simulator stops
//    on its Zeno guard. The first flagged sample's time and state are reported.
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "montecarlo/spill.hpp"
#include "montecarlo/table.hpp"

namespace ftaudit::montecarlo {

/// Least-squares line y = a + b x with correlation r (n >= 2 points, else NaNs).
struct LineFit {
  double intercept = 0.0;
  double slope = 0.0;
  double r = 0.0;
  std::size_t points = 0;
};
LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y);

/// A sequence of (x, y) pairs: source(f) calls f(x, y) for each pair, in the same order on
/// every call (a vector, or a Spill read back from disk).
using PairSource = std::function<void(const std::function<void(double, double)>&)>;
/// fit_line over a source, in two passes (mean, then centred sums): the same summation order,
/// and so the same bits, as fit_line over vectors holding the same pairs.
LineFit fit_line(const PairSource& pairs);

struct IndependenceOptions {
  double max_elasticity = 0.05;   ///< p on the top decades below this => saturated
  double top_decades = 3.0;       ///< decades of s (from the top) used for the tail fit
  std::optional<double> bound_s;  ///< corrected T (or T1) if known
};

/// Settling time against initial error size: verdict + fits. Unsettled runs
/// (T_s = +inf) count against independence.
nlohmann::json judge_independence(const std::vector<double>& size, const std::vector<double>& settle,
                                  const IndependenceOptions& opt);
/// The same over (size, settling time) pairs read from a source (a few passes, no copy).
nlohmann::json judge_independence(const PairSource& size_settle, const IndependenceOptions& opt);

struct SummaryOptions {
  std::string settle_metric = "settle_1pct_s";  ///< which band time is "settling_time_s"
  bool continuous_monitoring = false;
  double sampling_period_s = 0.0;   ///< for the sampled-monitoring note
  std::optional<double> t_bound_s;  ///< corrected T of Theorem 2 (bounds issue), if given
  std::string replay_dir;           ///< for replay commands in the evidence
  /// Why a run that ended ok has no settling time (NaN), reported with the count of such runs.
  /// The simulator's model gives NaN only when max|x_d| = 0 (sim_model.hpp).
  std::string settle_undefined_reason =
      "the settling bands are fractions of max|x_d|, and max|x_d| = 0 (a constant zero reference: "
      "reference.amplitude = 0), so each band is {0} and a settling time is undefined; judge convergence "
      "by max_abs_e1 or give the reference an amplitude > 0";
  /// Where the values kept for percentiles and the trend spill to disk ("" = the system's
  /// temporary directory; a sweep uses its output directory), and how many stay in memory.
  std::string spill_dir;
  std::size_t spill_buffer = std::size_t{1} << 16;
};

/// The summary computed as rows arrive (in index order): counts, minima and the first
/// offenders as they stream by; the values a percentile or the trend fit needs (settling
/// times, (size, settling time) of the ok runs, minimum inter-event times and their ratio to
/// the bound), 5 doubles per row at most, in Spills (montecarlo/spill.hpp): memory stays
/// bounded by SummaryOptions::spill_buffer whatever the number of rows, the rest goes to an
/// anonymous file. Rows themselves are not kept. summarize(t) is add() of every row, then
/// finish(): the same numbers, bit for bit, whatever the buffer size.
/// A slice with 0 samples gives the verdict no_samples (no evidence, never a success).
class SummaryAccumulator {
 public:
  SummaryAccumulator(const SweepTable& header, SummaryOptions opt);
  void add(const SampleRecord& r);
  nlohmann::json finish() const;
  std::uint64_t rows() const { return n_; }

 private:
  std::string replay(std::uint64_t idx) const;
  /// The columns add() reads, looked up once (-1: absent, read as NaN).
  struct Columns {
    int margin_e1 = -1, margin_e2 = -1, t_margin_e1 = -1, t_margin_e2 = -1, settle = -1;
    int min_iet = -1, iet_bound = -1, zeno = -1, zeno_t = -1;
    std::vector<int> margin_hi;  ///< margin_e3, margin_e4, ... (the order-n model), in order
    std::vector<int> zeno_x;     ///< zeno_x1, zeno_x2, ...: the state at zeno_t, as many as the table has
  };
  struct Worst {
    double v = HUGE_VAL;
    std::uint64_t idx = 0;
    double t = std::nan("");
    bool any = false;
  };
  /// The constraint check: violations, the worst margins and the first offenders.
  struct Constraints {
    std::size_t violations = 0;
    Worst w1, w2;
    std::vector<Worst> w_hi;  ///< e3, e4, ... (parallel to Columns::margin_hi)
    std::vector<std::uint64_t> first_violators;
  };
  /// The settling times of e1: the values, the unsettled and undefined runs, the largest, and
  /// (size, settling time) of the ok runs for the independence trend.
  struct Settling {
    Spill<1> st;
    std::size_t unsettled = 0, undefined = 0;
    double min = HUGE_VAL, max = -1;
    std::uint64_t max_idx = 0;
    Spill<2> size_settle;
  };
  /// The minimum inter-event times, their ratio to the bound, the smallest and the runs below it.
  struct InterEvent {
    Spill<1> miet, ratio;
    double best = HUGE_VAL;
    std::uint64_t best_idx = 0;
    std::vector<double> best_coords;
    std::size_t below = 0;
    std::vector<std::uint64_t> below_idx;
  };
  /// The Zeno-like runs: how many, and the first.
  struct Zeno {
    std::size_t flagged = 0;
    nlohmann::json first = nullptr;
  };
  SweepTable head_;  ///< columns only
  SummaryOptions opt_;
  Columns col_;
  int c1_ = -1, c2_ = -1;
  std::size_t n_ = 0;
  std::map<std::string, std::size_t> status_;
  Constraints con_;
  Settling set_;
  InterEvent iet_;
  Zeno zeno_;
};

/// The deterministic summary of a sweep table: statistics, checks and verdicts.
nlohmann::json summarize(const SweepTable& t, const SummaryOptions& opt);

/// Median of finite values (NaN if none); sorts a copy.
double median(std::vector<double> v);
/// Percentile by nearest rank (q in [0,1]) of finite values.
double percentile(std::vector<double> v, double q);

/// JSON number, or null for NaN/inf (JSON has neither).
nlohmann::json json_number(double v);

}  // namespace ftaudit::montecarlo
