#include "sim_host/cli/app.hpp"

#include <iostream>

#include "sim_host/result.hpp"

namespace vertebra::sim::cli {

int run_app(CLI::App& app, int argc, const char* const* argv) {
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
