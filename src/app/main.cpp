// ftaudit: audit of Zhang et al., Actuators 2025, 14, 231.
// The only translation unit that links every folder: it registers each folder's
// subcommands and maps errors to exit codes (src/core/cli.hpp).
#include <iostream>
#include <string>

#include "src/core/cli.hpp"
#include "src/core/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"ftaudit: numerical and rigorous audit of a fixed-time event-triggered control paper"};
  app.require_subcommand(1);
  app.fallthrough(false);
  ftaudit::sim::register_cli(app);
  ftaudit::lemmas::register_cli(app);
  ftaudit::montecarlo::register_cli(app);
  if (argc > 1 && argv[1][0] != '-') {  // CLI11 would say "A subcommand is required"
    std::string known;
    for (const auto* sub : app.get_subcommands({})) known += (known.empty() ? "" : " | ") + sub->get_name();
    bool found = false;
    for (const auto* sub : app.get_subcommands({})) found = found || sub->check_name(argv[1]);
    if (!found) {
      std::cerr << "ftaudit: error: " << ftaudit::InvalidParameter("subcommand", argv[1], known).what() << '\n';
      return static_cast<int>(ftaudit::ExitCode::invalid_input);
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return static_cast<int>(ftaudit::ExitCode::invalid_input);
  } catch (const ftaudit::InvalidParameter& e) {
    std::cerr << "ftaudit: error: " << e.what() << '\n';
    return static_cast<int>(ftaudit::ExitCode::invalid_input);
  } catch (const ftaudit::SolverFailure& e) {
    std::cerr << "ftaudit: " << e.what() << '\n';
    return static_cast<int>(ftaudit::ExitCode::failure);
  } catch (const ftaudit::CommandFailed& e) {
    std::cerr << "ftaudit: " << e.what() << '\n';
    return static_cast<int>(e.code());
  } catch (const std::exception& e) {
    std::cerr << "ftaudit: internal error: " << e.what() << '\n';
    return static_cast<int>(ftaudit::ExitCode::failure);
  }
  return static_cast<int>(ftaudit::ExitCode::ok);
}
