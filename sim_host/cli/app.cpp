#include "sim_host/cli/app.hpp"

#include <iostream>

#include "sim_host/result.hpp"
#include "sim_host/version.hpp"

namespace vertebra::sim::cli {

namespace {
std::string g_command_line;
}

const std::string& command_line() { return g_command_line; }

int run_app(CLI::App& app, int argc, const char* const* argv) {
  g_command_line.clear();
  for (int i = 0; i < argc; ++i) {
    if (i > 0) g_command_line += ' ';
    const std::string arg = argv[i];
    const bool plain = !arg.empty() && arg.find_first_of(" \t\"'\\$") == std::string::npos;
    g_command_line += plain ? arg : "'" + arg + "'";
  }
  app.set_version_flag("--version", std::string("vertebra ") + kVersion);
  app.require_subcommand(1);
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << app.get_name() << ": error: " << e.what() << "\n"
              << "Run with --help for more information.\n";
    return kExitUsage;
  } catch (const ExitStatus& e) {
    return e.status;
  } catch (const CommandError& e) {
    std::cerr << app.get_name() << ": error: " << e.what() << "\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << app.get_name() << ": internal error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

}  // namespace vertebra::sim::cli
