// `vertebra learn`: the simulator and every module node in one process, over the in-process CAN bus, in lockstep
// on a simulated clock, so a run is deterministic from its seed. The nodes are the firmware's app::ModuleNode
// over the host HAL (hal/host: InProcessPort, SimulatedJointIo, ManualClock); the plant side is PlantNode.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "firmware/app/robot_profile.hpp"
#include "sim_host/goal.hpp"
#include "sim_host/lockstep/run_faults.hpp"
#include "sim_host/result.hpp"
#include "sim_host/robot_config.hpp"

namespace vertebra::sim {
class Plant;
}  // namespace vertebra::sim

namespace vertebra::sim::lockstep {

struct CycleResult;
struct ModuleView;

// Watches a run as it goes (`learn --view`), on the runner's thread: started() once the plant is built, before
// the first cycle; cycle() after every control period, once that period's rows are logged. A slow observer slows
// the run down (the view paces it to its playback speed) but changes nothing in it. decisions() comes just before
// each cycle(), with that period's row of decisions.csv (decision_log.hpp): each module's deciding rule as text.
class RunObserver {
 public:
  virtual ~RunObserver() = default;
  virtual void started(const Plant& plant, const Mission& mission) = 0;
  virtual void decisions(const std::vector<std::string>& rules) { static_cast<void>(rules); }
  virtual void cycle(const Plant& plant, const CycleResult& result, const std::vector<ModuleView>& views) = 0;
};

struct ModuleKill {
  int module = 0;       // module id to stop
  double time_s = 0.0;  // simulated time from which its node is no longer run
};

struct LearnOptions {
  double seconds = 300.0;
  std::uint64_t seed = 1;
  std::string out;                 // output directory
  bool trajectory = true;          // write trajectory.bin
  double plant_timeout_s = 0.05;   // how long the plant waits for a module's MOTOR (simulated time)
  double poll_step_s = 0.001;      // simulated time between polls while waiting
  std::vector<ModuleKill> kills;   // failure injection
  FaultOptions faults;             // more of it: revives, stuck motors, frame loss, jitter, noise (run_faults.hpp)
  bool progress = false;           // --progress on stderr (run_progress.hpp)
  // Directory of the modules' learner images (firmware/app/learner_image.hpp), "" for none. Each node restores
  // DIR/module_<i>.image at start when it is there, and is asked over the bus to save it after the last cycle.
  std::string images;
  // An image in `images` that a module cannot use (another profile or capacity, another module's, corrupt):
  // false, the run refuses before it starts and names them, and nothing is written; true, each is moved
  // aside to module_<i>.image.<why> (image_files.hpp) and that module starts with no rules.
  bool fresh_images = false;
  // Called once the images are checked and before anything is written (the CLI prepares --out there), so a
  // refused run leaves --out as it was.
  std::function<Result<void>()> before_writing;
  Mission mission;                 // the goal and the reward (goal.hpp)
  std::string command_line;        // recorded in summary.json
  RunObserver* observer = nullptr; // not owned; none by default
};

// Runs and writes DIR/{log.csv,summary.json,trajectory.bin,learning.csv,decisions.csv,rules/module_<i>.txt}. Returns the summary.
// The files are written in DIR/.incomplete-run/ and moved into DIR at the end (run_dir.hpp: StagedRun), so a
// run that fails leaves none of them. With LearnOptions::images, each module's entry in summary.json also
// says what it restored, moved aside and saved, and summary["images"] counts them: "save_failures" > 0 means
// some live module's image was not saved (the CLI then exits non-zero).
Result<nlohmann::json> run_learn(const LoadedConfig& config, const app::RobotProfile& profile,
                                 const LearnOptions& options);

// DIR/module_<module>.image: where a run with images keeps that module's learner image (learn, hil).
std::string image_path(const std::string& dir, int module);

// The seed of module `module`'s node for run seed `seed` (splitmix64 of both; distinct per module).
std::uint64_t module_seed(std::uint64_t seed, int module);

}  // namespace vertebra::sim::lockstep
