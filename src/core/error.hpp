#pragma once
// Error vocabulary shared by every folder.
//
// - InvalidParameter: a broken precondition on user input (a field of a scenario,
//   a CLI option). Carries the field, the offending value and the allowed range;
//   the CLI maps it to exit code 2 (ExitCode::invalid_input) before any work.
// - SolverFailure: a numerical failure during a run (a CVODE return code or a
//   non-finite value): time, state and the named code.
// - FTAUDIT_THROW_UNLESS(cond, field, value, allowed): Drake-style precondition.
//
// Expected outcomes (a refuted claim, an empty box, a violated constraint) are
// values, never exceptions.
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "src/core/text.hpp"

namespace ftaudit {

enum class ExitCode : int { ok = 0, failure = 1, invalid_input = 2 };

class InvalidParameter : public std::invalid_argument {
 public:
  InvalidParameter(std::string field, std::string value, std::string allowed)
      : std::invalid_argument("invalid " + field + " = " + shorten(value) + " (allowed: " + allowed + ")"),
        field_(std::move(field)),
        value_(shorten(value)),
        allowed_(std::move(allowed)) {}
  const std::string& field() const noexcept { return field_; }
  const std::string& value() const noexcept { return value_; }
  const std::string& allowed() const noexcept { return allowed_; }

 private:
  /// The value as typed, cut to 200 characters (a 10 MB string is not echoed in full).
  static std::string shorten(const std::string& v) {
    return v.size() <= 200 ? v : v.substr(0, 200) + "... (" + std::to_string(v.size()) + " characters)";
  }
  std::string field_, value_, allowed_;
};

class SolverFailure : public std::runtime_error {
 public:
  SolverFailure(std::string what, double t, std::vector<double> state, int code, std::string code_name)
      : std::runtime_error(format(what, t, state, code, code_name)),
        t_(t),
        state_(std::move(state)),
        code_(code),
        code_name_(std::move(code_name)) {}
  double t() const noexcept { return t_; }
  const std::vector<double>& state() const noexcept { return state_; }
  int code() const noexcept { return code_; }
  const std::string& code_name() const noexcept { return code_name_; }

 private:
  static std::string format(const std::string& what, double t, const std::vector<double>& x, int code,
                            const std::string& name) {
    std::ostringstream os;
    os.precision(17);
    os << "solver failure: " << what << " at t = " << t << ", state = [";
    for (std::size_t i = 0; i < x.size(); ++i) os << (i ? ", " : "") << x[i];
    os << "], code = " << code << " (" << name << ")";
    return os.str();
  }
  double t_;
  std::vector<double> state_;
  int code_;
  std::string code_name_;
};

/// Failure of a command that is neither bad input nor a solver failure.
class CommandFailed : public std::runtime_error {
 public:
  explicit CommandFailed(const std::string& what, ExitCode code = ExitCode::failure)
      : std::runtime_error(what), code_(code) {}
  ExitCode code() const noexcept { return code_; }

 private:
  ExitCode code_;
};

namespace detail {
/// The value as the user typed it: a double in its shortest form that reads back to the same
/// bits ("0.1", not 0.10000000000000001), anything else as a stream prints it.
template <class T>
std::string to_repr(const T& v) {
  if constexpr (std::is_floating_point_v<T>) {
    return format_lossless(static_cast<double>(v));
  } else {
    std::ostringstream os;
    os << v;
    return os.str();
  }
}
}  // namespace detail

}  // namespace ftaudit

/// Throws InvalidParameter(field, value, allowed) unless cond holds.
#define FTAUDIT_THROW_UNLESS(cond, field, value, allowed)                                       \
  do {                                                                                          \
    if (!(cond)) {                                                                              \
      throw ::ftaudit::InvalidParameter((field), ::ftaudit::detail::to_repr(value), (allowed)); \
    }                                                                                           \
  } while (false)
