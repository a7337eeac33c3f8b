// vertebra learn: the robot learns to move. The simulator and one module node per joint (snake) or module
// (multiped) run in one process over the in-process CAN bus, deterministic from --seed.
#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>
#include <sstream>

#include "sim_host/cli/app.hpp"
#include "sim_host/cli/fault_flags.hpp"
#include "sim_host/cli/learn_report.hpp"
#include "sim_host/cli/live_view.hpp"
#include "sim_host/cli/run_flags.hpp"
#include "sim_host/lockstep/learn_runner.hpp"
#include "sim_host/lockstep/profile_config.hpp"
#include "sim_host/run_dir.hpp"

namespace vertebra::sim::cli {
namespace {

struct LearnCommand {
  RobotFlags robot;
  RunFlags run;
  MissionFlags mission;
  bool no_trajectory = false;
  bool progress = false;
  bool view = false;
  long view_frames = 0;
  std::string view_screenshot;
  std::vector<std::string> kills;
  FaultFlags faults;
  std::string images;
  bool fresh_images = false;
};

// Image save failures in summary.json (run_learn counts them).
int image_save_failures(const nlohmann::json& summary) {
  const auto images = summary.find("images");
  if (images == summary.end()) return 0;
  return images->value("save_failures", 0);
}

void run_learn_command(const LearnCommand& cmd) {
  const LoadedConfig loaded = load_robot(cmd.robot);
  auto profile = lockstep::load_profile(loaded);
  if (!profile) throw CommandError(profile.error().message);
  lockstep::LearnOptions options;
  options.seconds = cmd.run.seconds;
  options.seed = cmd.run.seed;
  options.out = cmd.run.out;
  options.trajectory = !cmd.no_trajectory;
  options.progress = cmd.progress;
  options.images = cmd.images;
  options.fresh_images = cmd.fresh_images;
  options.mission = mission_from_flags(cmd.mission, loaded.robot.kind);
  options.command_line = command_line();
  // --out is prepared (an earlier run's files refused, or removed with --overwrite) only once the images are
  // known to be usable, so a refused run leaves --out as it was.
  options.before_writing = [&cmd]() -> Result<void> { return prepare_run_dir(cmd.run.out, cmd.run.overwrite); };
  for (const std::string& k : cmd.kills) options.kills.push_back(parse_kill(k, profile->modules));
  options.faults = fault_options(cmd.faults, profile->modules);
  if (cmd.view_frames > 0 && !cmd.view) throw CommandError("--view-frames needs --view");
  if (!cmd.view_screenshot.empty() && cmd.view_frames == 0) throw CommandError("--view-screenshot needs --view-frames N");
  if (cmd.view && !viewer_built()) {
    throw CommandError(std::string("--view: ") + kNoViewer);
  }
  const auto start = std::chrono::steady_clock::now();
  std::optional<Result<nlohmann::json>> result;
  const auto learn = [&](lockstep::RunObserver* observer) {
    lockstep::LearnOptions watched = options;
    watched.observer = observer;
    result.emplace(lockstep::run_learn(loaded, *profile, watched));
  };
  if (cmd.view) {
    learn_with_view(cmd.run.out, learn, cmd.view_frames, cmd.view_screenshot);
  } else {
    learn(nullptr);
  }
  auto& summary = *result;
  if (!summary) throw CommandError(summary.error().message);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  print_learning_summary(*summary, wall);
  std::printf("wrote %s/{log.csv,learning.csv,decisions.csv,summary.json%s,rules/}\n", cmd.run.out.c_str(),
              cmd.no_trajectory ? "" : ",trajectory.bin");
  if (cmd.images.empty()) return;
  const int failures = image_save_failures(*summary);
  if (failures > 0) {
    std::fprintf(stderr, "%d learner image%s NOT saved in %s (summary.json: module_stats[].image.save_error)\n",
                 failures, failures == 1 ? "" : "s", cmd.images.c_str());
    throw ExitStatus{kExitImagesNotSaved};
  }
  std::printf("learner images in %s/module_<i>.image\n", cmd.images.c_str());
}

}  // namespace

void add_learn_command(CLI::App& app) {
  auto state = std::make_shared<LearnCommand>();
  CLI::App* cmd = app.add_subcommand("learn", "The robot learns to move: simulator and module nodes in one process");
  add_robot_flags(*cmd, state->robot);
  add_run_flags(*cmd, state->run, 300.0, "Simulated seconds of learning");
  add_mission_flags(*cmd, state->mission);
  cmd->add_flag("--no-trajectory", state->no_trajectory, "Do not write trajectory.bin");
  cmd->add_flag("--progress", state->progress,
                "On stderr: percentage done, time left, the 10 s mean of net progress and the rule counts over all "
                "modules (a bar on a terminal, a line every 10 simulated seconds otherwise)");
  cmd->add_flag("--view", state->view,
                "Show the run live in a window (paced to the window's playback speed); closing the window ends the "
                "view, not the run");
  cmd->add_option("--view-frames", state->view_frames, "With --view: close the window after N frames (scripted runs)")
      ->check(CLI::Range(1L, 100000000L))
      ->type_name("N");
  cmd->add_option("--kill", state->kills, "Stop a module's node at a simulated time, MODULE@SECONDS (repeatable)");
  add_fault_flags(*cmd, state->faults);
  cmd->add_option("--images", state->images,
                  "Directory of the modules' learner images: each restores DIR/module_<i>.image if present and "
                  "saves it (service kSaveRules, written atomically) after the last cycle; exit status 3 if a "
                  "live module's image was not saved")
      ->type_name("DIR");
  cmd->add_option("--view-screenshot", state->view_screenshot, "With --view-frames: save the last frame as a PNG")
      ->type_name("FILE");
  cmd->add_flag("--fresh-images", state->fresh_images,
                "An image in --images that cannot be used (another robot profile or capacity, another module's, "
                "corrupt) is moved aside to module_<i>.image.<why> and that module starts with no rules (without "
                "this flag such a run is refused before it starts)");
  cmd->callback([state] { run_learn_command(*state); });
}

}  // namespace vertebra::sim::cli
