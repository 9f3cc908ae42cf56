#pragma once
// The report of `ftaudit bounds`: rigorous enclosures of Lemma 1 (eqs. 3-7),
// Theorem 1 (eqs. 23-25) and Theorem 2 (eqs. 59, 66-68) of Zhang et al.
// (Actuators 2025, 14, 231), printed and corrected, at theta in {0.25, 0.5, 0.75,
// 0.9}, plus the trade-off table T(theta) vs size of Xi(theta). The mathematics
// of each entry is in lemma1.hpp, theorem1.hpp, theorem2.hpp and docs/bounds.md.
//
// Entry: {"id", "example", "form" (printed | corrected | derived), "theta" (or
// null), "enclosure": [lo, hi], "quantity", "equation", "parameters": {key: [lo,
// hi]}, "constants": {...}, "erratum" (printed entries that differ), "relation_to_printed"
// (corrected entries: printed_lower | printed_higher | overlap)}.
// Every number is an outward-rounded enclosure; none is NaN or infinite (a
// non-finite enclosure raises CommandFailed instead of reaching the output).
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "lemmas/bounds/bound_inputs.hpp"

namespace ftaudit::lemmas::bounds {

/// The four reported theta values, as decimal text.
const std::vector<std::string>& report_thetas();
/// The trade-off grid over (0, 1): 0.05, 0.10, ..., 0.95, 0.99.
const std::vector<std::string>& tradeoff_thetas();

/// {"entries": [...], "tradeoff": [...], "D1": {...}} for one example.
nlohmann::json bounds_report(const BoundInputs& in);

/// Finds the entry (id, form, theta text or "" for none) in a report; throws
/// std::out_of_range when absent. For tests and the closed-loop check.
const nlohmann::json& find_entry(const nlohmann::json& report, const std::string& id, const std::string& form,
                                 const std::string& theta = "");

/// The order-n table of Theorem 2 (docs/bounds.md, "Theorem 2 for any n"): for r in {1, 2} and
/// n = 2..16 at theta = 0.5 (the decisions do not depend on theta: both T are proportional to
/// 1/theta), the enclosures of gamma2 (eq. 66) and T (eq. 68), printed and corrected, and the
/// verdicts
///   eq66: "unsound" when lo(printed gamma2) > hi(corrected gamma2) (the printed inequality claims
///         a faster decay than Lemmas 3-4 prove), "conservative" when hi(printed) < lo(corrected),
///         "undecided" when the enclosures overlap;
///   eq68: "unsound" when hi(printed T) < lo(corrected T), "conservative" when
///         lo(printed T) > hi(corrected T), "undecided" otherwise.
/// "first_unsound" per r: the smallest n <= kFirstUnsoundScan with each verdict "unsound" (null if
/// none), found by a scan over every n (steps beyond 16 reuse k21, k22, so A, B stay those of n = 16).
/// {"example", "theta", "rows": [...], "first_unsound": [{"r", "eq66", "eq68", "scan_max"}]}.
inline constexpr int kFirstUnsoundScan = 100000;
nlohmann::json n_table(const BoundInputs& in, Theorem2Mutation m = Theorem2Mutation::none);
/// Markdown of n_table (enclosures printed outward-rounded to 10 significant digits).
std::string format_n_table_md(const nlohmann::json& table);

/// Human-readable lines of a report.
std::string format_report(const nlohmann::json& report);
/// Tab-separated trade-off table (header + one row per theta and example).
std::string format_tradeoff_tsv(const std::vector<nlohmann::json>& reports);

}  // namespace ftaudit::lemmas::bounds
