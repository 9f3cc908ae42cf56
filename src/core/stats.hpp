#pragma once
// Order statistics and settling times shared by the run metrics and the sweeps.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <vector>

namespace ftaudit {

/// Linear-interpolation percentile (Hyndman-Fan type 7) of sorted, NaN-free x (non-empty);
/// where the upper neighbour is infinite, the lower one.
inline double percentile_sorted(const std::vector<double>& x, double q) {
  const double pos = q * static_cast<double>(x.size() - 1);
  const auto k = static_cast<std::size_t>(std::floor(pos));
  if (k + 1 >= x.size()) return x.back();
  const double w = pos - static_cast<double>(k);
  if (w == 0.0 || !std::isfinite(x[k + 1])) return x[k];
  return x[k] + w * (x[k + 1] - x[k]);
}

/// percentile_sorted() of v without its NaNs (NaN when none is left).
inline double percentile(std::vector<double> v, double q) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return std::isnan(x); }), v.end());
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  return percentile_sorted(v, q);
}

/// First time t[i] from which v stays <= level up to the last sample; none if the last
/// sample is above it.
inline std::optional<double> enter_and_stay(const std::vector<double>& t, const std::vector<double>& v, double level) {
  if (t.empty()) return std::nullopt;
  std::size_t last_above = t.size();
  for (std::size_t i = t.size(); i-- > 0;)
    if (v[i] > level) {
      last_above = i;
      break;
    }
  if (last_above == t.size()) return t.front();
  if (last_above + 1 == t.size()) return std::nullopt;
  return t[last_above + 1];
}

}  // namespace ftaudit
