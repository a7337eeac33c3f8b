// `vertebra view`, `vertebra render` and `learn --view` in a build without the viewer's libraries: the commands
// exist, and say what to install.
#include <memory>
#include <string>

#include "sim_host/cli/app.hpp"
#include "sim_host/cli/live_view.hpp"

namespace vertebra::sim::cli {
namespace {

[[noreturn]] void missing(const std::string& what) { throw CommandError(what + ": " + kNoViewer); }

void add_stub(CLI::App& app, const char* name, const char* help) {
  CLI::App* cmd = app.add_subcommand(name, help);
  cmd->allow_extras();
  cmd->callback([name] { missing(std::string("vertebra ") + name); });
}

}  // namespace

void add_view_command(CLI::App& app) { add_stub(app, "view", "Replay a run in a window (not in this build)"); }
void add_render_command(CLI::App& app) { add_stub(app, "render", "Render a run to MP4 or PNG (not in this build)"); }

bool viewer_built() { return false; }

void learn_with_view(const std::string&, const std::function<void(lockstep::RunObserver*)>&, long, const std::string&) {
  missing("vertebra learn --view");
}

}  // namespace vertebra::sim::cli
