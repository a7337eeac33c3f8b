// vertebra view: replay a run's trajectory.bin in a window, with the panel of its curves and rules
// (sim_host/viz/viewer.hpp, docs/viewer.md). --frames N with --screenshot FILE draws N frames, saves the last
// and exits (for tests and scripted pictures under Xvfb).
#include <memory>
#include <optional>
#include <string>

#include "sim_host/cli/app.hpp"
#include "sim_host/cli/view_flags.hpp"
#include "sim_host/viz/run_data.hpp"
#include "sim_host/viz/viewer.hpp"

namespace vertebra::sim::cli {
namespace {

struct ViewCommand {
  std::string run_dir;
  std::string camera = "follow";
  double speed = 1.0;
  std::optional<double> from;
  std::string size = "1280x800";
  long frames = 0;
  std::string screenshot;
};

void run_view_command(const ViewCommand& cmd) {
  if (!cmd.screenshot.empty() && cmd.frames == 0) throw CommandError("--screenshot needs --frames N (the frame to save)");
  const PictureSize size = parse_picture_size(cmd.size, "--size");
  viz::ViewerOptions options;
  options.width = size.width;
  options.height = size.height;
  options.camera = parse_camera_flag(cmd.camera, "--camera", true);
  options.speed = cmd.speed;
  options.from = cmd.from;
  options.frames = cmd.frames;
  options.screenshot = cmd.screenshot;
  options.title = "vertebra view " + cmd.run_dir;
  auto run = viz::load_run(cmd.run_dir, {.trajectory = true, .log = false});
  if (!run) throw CommandError(run.error().message);
  viz::SceneSource source(std::move(run.value()));
  if (auto ok = viz::run_viewer(source, options); !ok) throw CommandError(ok.error().message);
  if (!cmd.screenshot.empty()) std::printf("wrote %s\n", cmd.screenshot.c_str());
}

}  // namespace

void add_view_command(CLI::App& app) {
  auto state = std::make_shared<ViewCommand>();
  CLI::App* cmd = app.add_subcommand("view", "Replay a run in a window: the robot, its path, the goal, speed curves, rules");
  cmd->add_option("RUN_DIR", state->run_dir, "A run's output directory (trajectory.bin; log.csv, learning.csv, decisions.csv, rules/)")
      ->required();
  cmd->add_option("--camera", state->camera, "follow, top, side or orbit")->type_name("MODE")->capture_default_str();
  cmd->add_option("--speed", state->speed, "Playback speed, x real time")->check(CLI::Range(0.05, 100.0))->capture_default_str();
  cmd->add_option("--from", state->from, "Start at this simulated time (s)")->check(CLI::NonNegativeNumber)->type_name("S");
  cmd->add_option("--size", state->size, "Window size, WIDTHxHEIGHT")->type_name("WxH")->capture_default_str();
  cmd->add_option("--frames", state->frames, "Draw N frames and exit (each stands for 1/30 s)")
      ->check(CLI::Range(1L, 1000000L))
      ->type_name("N");
  cmd->add_option("--screenshot", state->screenshot, "With --frames: save the last frame drawn as a PNG")->type_name("FILE");
  cmd->callback([state] { run_view_command(*state); });
}

}  // namespace vertebra::sim::cli
