// Branch-and-bound prover; see lemmas/prover/prover.hpp.
#include "lemmas/prover/prover.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "src/core/enum_names.hpp"

namespace ftaudit::lemmas::prover {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Task {
  Box box;
  int depth;
};

/// Split point of a coordinate: the midpoint, or a finite point of an infinite side.
double split_point(const Interval& x) {
  const double l = x.lower(), u = x.upper();
  if (u == kInf && l == -kInf) return 0.0;
  if (u == kInf) return std::max(1.0, 4.0 * l);
  if (l == -kInf) return std::min(-1.0, 4.0 * u);
  return l / 2 + u / 2;
}

double safe_mid(const Interval& x) {
  const double l = x.lower(), u = x.upper();
  if (std::isfinite(l) && std::isfinite(u)) {
    const double m = l / 2 + u / 2;  // cannot overflow
    return std::min(std::max(m, l), u);
  }
  return split_point(x);
}

double width(const Interval& x) {
  return x.upper() - x.lower();
}

bool degenerate(const Interval& x) {
  return x.lower() == x.upper();
}

Box centre(const Box& b) {
  Box c;
  c.reserve(b.size());
  for (const Interval& x : b) c.emplace_back(safe_mid(x));
  return c;
}

}  // namespace

namespace {
constexpr EnumName<Status> kStatusNames[] = {
    {"proved", Status::proved}, {"refuted", Status::refuted}, {"undecided", Status::undecided}};
}  // namespace

std::string to_string(Status s) {
  return name_of(kStatusNames, s);
}

Result prove(const Claim& claim, const Options& options) {
  const auto t0 = std::chrono::steady_clock::now();
  Result res;
  std::vector<Task> work;
  work.push_back({claim.domain, 0});
  std::string last_error;
  auto finish = [&](Status s) {
    res.status = s;
    res.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return res;
  };
  auto keep_remaining = [&](const Box& b) {
    ++res.remaining_count;
    if (res.remaining.size() < 64) res.remaining.push_back(b);
  };

  while (!work.empty()) {
    if (res.boxes >= options.max_boxes) {
      for (const Task& t : work) keep_remaining(t.box);
      res.why = "box budget of " + std::to_string(options.max_boxes) + " exhausted";
      return finish(Status::undecided);
    }
    Task task = std::move(work.back());
    work.pop_back();
    ++res.boxes;
    const Box& box = task.box;

    // Rule 1: enclosure.
    std::optional<Interval> g;
    try {
      g = ia::checked(claim.value(box));
    } catch (const std::exception& e) {
      ++res.rules.errors;
      last_error = e.what();
    }
    if (g && g->lower() >= 0.0) {
      ++res.rules.enclosure;
      continue;
    }
    if (g && g->upper() < 0.0) {
      res.witness = box;
      res.witness_value = *g;
      res.why = "enclosure of g on the witness box is certainly < 0";
      return finish(Status::refuted);
    }
    // Rule 2: probe the centre.
    const Box c = centre(box);
    std::optional<Interval> gc;
    try {
      gc = ia::checked(claim.value(c));
    } catch (const std::exception& e) {
      ++res.rules.errors;
      last_error = e.what();
    }
    if (options.probe_centres && gc && gc->upper() < 0.0) {
      res.witness = c;
      res.witness_value = *gc;
      res.why = "enclosure of g at the witness point is certainly < 0";
      return finish(Status::refuted);
    }
    // Rules 3 and 4: gradient.
    if (claim.gradient) {
      std::optional<std::vector<Interval>> dg;
      try {
        dg = claim.gradient(box);
        for (const Interval& d : *dg) ia::checked(d);
      } catch (const std::exception& e) {
        ++res.rules.errors;
        last_error = e.what();
        dg.reset();
      }
      if (dg) {
        Box face = box;
        bool reduced = false;
        for (std::size_t i = 0; i < box.size(); ++i) {
          if (degenerate(box[i])) continue;
          // Only finite faces: the minimum of a function monotone towards an
          // infinite bound is a limit, not a value we can enclose.
          if ((*dg)[i].lower() >= 0.0 && std::isfinite(box[i].lower())) {
            face[i] = Interval(box[i].lower());
            reduced = true;
          } else if ((*dg)[i].upper() <= 0.0 && std::isfinite(box[i].upper())) {
            face[i] = Interval(box[i].upper());
            reduced = true;
          }
        }
        if (reduced) {
          ++res.rules.monotone_face;
          work.push_back({std::move(face), task.depth});
          continue;
        }
        bool finite = gc.has_value();
        for (const Interval& x : box) finite = finite && std::isfinite(width(x));
        if (finite) {
          try {
            Interval mv = *gc;
            for (std::size_t i = 0; i < box.size(); ++i) {
              mv += (*dg)[i] * (box[i] - c[i].lower());
            }
            ia::checked(mv);
            if (mv.lower() >= 0.0) {
              ++res.rules.mean_value;
              continue;
            }
          } catch (const std::exception& e) {
            ++res.rules.errors;
            last_error = e.what();
          }
        }
      }
    }
    // Rule 5: bisect the widest coordinate.
    std::size_t k = 0;
    double wk = -1.0;
    for (std::size_t i = 0; i < box.size(); ++i) {
      const double w = width(box[i]);
      if (w > wk) {
        wk = w;
        k = i;
      }
    }
    const double m = box.empty() ? 0.0 : safe_mid(box[k]);
    if (task.depth >= options.max_depth || box.empty() || wk <= 0.0 || !(m > box[k].lower()) || !(m < box[k].upper())) {
      keep_remaining(box);
      if (res.why.empty()) {
        res.why = task.depth >= options.max_depth ? "maximum depth " + std::to_string(options.max_depth) + " reached"
                                                  : "a box cannot be split further (width of one ulp or a point)";
        if (!last_error.empty()) res.why += "; last evaluation error: " + last_error;
      }
      continue;
    }
    ++res.rules.bisected;
    Box left = box, right = box;
    left[k] = Interval(box[k].lower(), m);
    right[k] = Interval(m, box[k].upper());
    work.push_back({std::move(right), task.depth + 1});
    work.push_back({std::move(left), task.depth + 1});
  }
  if (res.remaining_count > 0) return finish(Status::undecided);
  res.why = "every box closed";
  return finish(Status::proved);
}

nlohmann::json bound_json(double v) {
  if (v == kInf) return "inf";
  if (v == -kInf) return "-inf";
  return v;
}

nlohmann::json interval_json(const Interval& x) {
  return nlohmann::json::array({bound_json(x.lower()), bound_json(x.upper())});
}

nlohmann::json box_json(const Box& box, const std::vector<std::string>& variables) {
  nlohmann::json j = nlohmann::json::object();
  for (std::size_t i = 0; i < box.size(); ++i) {
    std::string name = "x";
    if (i < variables.size()) {
      name = variables[i];
    } else {
      name.append(std::to_string(i));
    }
    j[name] = interval_json(box[i]);
  }
  return j;
}

nlohmann::json to_json(const Result& r, const std::vector<std::string>& variables) {
  nlohmann::json j;
  j["status"] = to_string(r.status);
  j["boxes"] = r.boxes;
  j["time_s"] = r.time_s;
  j["rules"] = {{"enclosure", r.rules.enclosure},
                {"monotone_face", r.rules.monotone_face},
                {"mean_value", r.rules.mean_value},
                {"bisected", r.rules.bisected},
                {"evaluation_errors", r.rules.errors}};
  j["why"] = r.why;
  if (r.witness) {
    j["witness"] = box_json(*r.witness, variables);
    j["witness_value"] = interval_json(*r.witness_value);
  }
  if (r.status == Status::undecided) {
    j["remaining_count"] = r.remaining_count;
    nlohmann::json rem = nlohmann::json::array();
    for (const Box& b : r.remaining) rem.push_back(box_json(b, variables));
    j["remaining"] = rem;
  }
  return j;
}

}  // namespace ftaudit::lemmas::prover
