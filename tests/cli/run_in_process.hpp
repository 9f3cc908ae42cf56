#pragma once
// Runs one ftaudit subcommand in-process, as `ftaudit SUBCOMMAND ARGS...` would: `reg` adds the
// subcommand to a fresh CLI11 app (register_cli, register_compare_cli, ...), the arguments are
// parsed (the subcommand's callback does the work) and what it printed on stdout is returned.
// Exceptions (InvalidParameter, ...) propagate to the test, with std::cout restored.
#include <CLI/CLI.hpp>

#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace ftaudit::testing {

template <class Register>
std::string run_in_process(Register&& reg, const std::string& subcommand, std::vector<std::string> args) {
  CLI::App app{"test"};
  reg(app);
  args.insert(args.begin(), subcommand);
  std::vector<const char*> argv{"ftaudit"};
  for (auto& a : args) argv.push_back(a.c_str());
  std::ostringstream out;
  auto* old = std::cout.rdbuf(out.rdbuf());
  struct Restore {
    std::streambuf* old;
    ~Restore() { std::cout.rdbuf(old); }
  } restore{old};
  app.parse(static_cast<int>(argv.size()), argv.data());
  return out.str();
}

}  // namespace ftaudit::testing
