// The one report path of every learning run, whichever bus carried it (the in-process runner and the SocketCAN
// simulator both use it, so their files and summary.json keys are the same):
//   RunFiles            opens log.csv, learning.csv and trajectory.bin (the recorder and the learning log), and
//                       after every cycle writes their rows and the `--progress` line;
//   read_out_modules()  after the last cycle: every module's rule table over the bus (the service transfer),
//                       its counters as the plant node heard them (module_counters()), and, when the run keeps
//                       learner images, the save-rules request and what it saved;
//   RunFiles::report()  the learning metrics (LearningLog::finish), the module failures the plant detected, the
//                       bus statistics, and per module its rules (DIR/rules/module_<i>.txt, formatted from the
//                       records read over the bus) and its counters, into summary.json's keys.
// Every figure comes from the frames: the rule counts from the STATUS summaries, the decisions from the SAMPLE
// frames, the other counters from the STATUS error pages (plant_node.hpp, ModuleHeard). The only figures that
// do not are what a runner did with the learner image files before the first cycle (ImageStart, below).
#pragma once

#include <cstdint>
#include <cstdio>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "firmware/app/node_counters.hpp"
#include "firmware/app/robot_profile.hpp"
#include "hal/host/in_process_bus.hpp"
#include "protocol/rule_record.hpp"
#include "protocol/service.hpp"
#include "sim_host/lockstep/learning_log.hpp"
#include "sim_host/lockstep/learning_progress.hpp"
#include "sim_host/lockstep/plant_node.hpp"
#include "sim_host/lockstep/rule_readout.hpp"
#include "sim_host/plant.hpp"
#include "sim_host/progress.hpp"
#include "sim_host/recorder.hpp"
#include "sim_host/reference_speeds.hpp"
#include "sim_host/result.hpp"
#include "sim_host/robot_config.hpp"

namespace vertebra::sim::lockstep {

struct ModuleReport {
  int module = 0;
  // The module's rule table as the service transfer gave it; empty with `rules_error` set when it could not be
  // read (a dead node): then no rule file is written for it.
  std::vector<protocol::RuleRecord> rules;
  std::optional<std::string> rules_error;
  nlohmann::json stats = nlohmann::json::object();  // module_counters(), and `image` with learner images
};

struct RunFacts {
  std::string mode;          // "in-process" or "socketcan"
  std::uint32_t cycles = 0;  // control cycles run
  std::string command_line;
};

// The reference gait for the run's body (configs/reference_speeds.toml), loaded before the run so the learning
// metrics can watch for fractions of its speed as the run goes; none, said on stderr, when it cannot be loaded.
ReferenceLookup load_run_reference(const LoadedConfig& config);

// `seconds` of bus traffic: frames (in all and per message type), frames/s, worst-case bits (with stuffing) and
// the load they make at 500 kbit/s and 1 Mbit/s (protocol/bus_load.hpp).
nlohmann::json bus_summary(const hal::BusStats& stats, double seconds);

// module_stats[i]'s counters, all from frames the plant node heard: `common_rules` and `specific_rules` (the
// latest STATUS summary), `failed` (the plant's own verdict), `decisions` and `random_decisions` (the SAMPLE
// frames: one per decision), and the counters of the latest STATUS error pages, null while no page of that kind
// was heard: `malformed_frames`, `unknown_frames`, `receive_overruns`; `missing_rewards`, `missing_samples`,
// `table_overflows`; `send_failures`, `storage_errors`, `late_frames`; the liveness page's `peers_lost`,
// `peers_back`, `rewirings` and the wiring (`feeder_module`, `plays_head`); `role_changes`, `role_refusals`,
// `joint_stalls`; `implied_syncs`, `missing_sensors`, `estimated_phases`; `mended_samples`, `mended_rewards`,
// `gapped_horizons`. The pages rotate, one every `error_page_every` cycles, so their counters may be up to
// seven pages' time old.
nlohmann::json module_counters(const ModuleView& view, const ModuleHeard& heard);

// The counters of the liveness view, of lost frames and of joint stalls that the in-process runner reads off its
// nodes once the run is over, in place of the pages' values, which can be a rotation old (the other keys'
// staleness does not matter to the fault benchmarks; these are what they look at). Over SocketCAN they are the
// pages' values.
// Each is a summary key and the node's counter it is read from, so the list of keys and what the runner reads
// are one list.
struct NodeReadCounter {
  const char* key;
  std::uint32_t app::NodeCounters::*counter;
};
inline constexpr NodeReadCounter kNodeReadCounters[] = {
    {"peers_lost", &app::NodeCounters::peers_lost},
    {"peers_back", &app::NodeCounters::peers_back},
    {"rewirings", &app::NodeCounters::rewirings},
    {"role_changes", &app::NodeCounters::role_changes},
    {"role_refusals", &app::NodeCounters::role_refusals},
    {"implied_syncs", &app::NodeCounters::implied_syncs},
    {"estimated_phases", &app::NodeCounters::estimated_phases},
    {"gapped_horizons", &app::NodeCounters::gapped_horizons},
    {"mended_rewards", &app::NodeCounters::mended_rewards},
    {"mended_samples", &app::NodeCounters::mended_samples},
    {"joint_stalls", &app::NodeCounters::joint_stalls}};
// The wiring, read off the node the same way: the module it takes its phase from and whether it plays the head.
inline constexpr const char* kNodeReadWiring[] = {"feeder_module", "plays_head"};

// What a runner did with a module's learner image file before the first cycle: the one part of the report that
// does not come from the frames. A node restores its image inside init(), before it is on the bus, and no
// status page or parameter says whether that succeeded or why not (the counts alone could be read before cycle
// 0 with "read param rule_count" and "window_fill", but not the outcome); the refusal or the move aside of an
// unusable file is the host's business. The in-process runner creates the nodes and handles their files, so
// it knows; over SocketCAN each node says it on its own stderr and the supervisor checks the files before it
// starts them, so the simulator has none of it (ReadoutPlan::image_starts stays empty there).
struct ImageStart {
  std::string file;
  bool restored = false;
  int restored_rules = 0;    // 0 unless restored: a failed restore leaves nothing in the learner
  int restored_samples = 0;
  std::string restore_error;  // why the image could not be used ("" when it could, or there was none)
  std::string moved_aside;    // where it went (--fresh-images)
};

// What read_out_modules() does besides reading the rules.
struct ReadoutPlan {
  bool save_images = false;  // send every module the save-rules request, and ask what it saved
  // Per module (index module - 1), when the runner handled the image files itself (ImageStart); else empty.
  std::vector<ImageStart> image_starts;
  std::string images_dir;    // with image_starts: summary["images"]["dir"]
  // Why module `module` is not asked to save ("" to ask): the in-process runner stopped its node (--kill).
  std::function<std::string(int module)> save_skipped;
  // What the host's storage said about a refused save of module `module` ("" for nothing more).
  std::function<std::string(int module)> storage_error;
};

struct ModuleReadout {
  std::vector<ModuleReport> modules;
  int saved = 0;
  int save_failures = 0;
};

namespace report_detail {
nlohmann::json image_start_summary(const ImageStart& start);
}  // namespace report_detail

// After the last cycle: every module's rules over `client` and its counters from `plant`'s views; with
// `plan.save_images`, the save-rules request and the window it saved ("read param window_fill"). `wait_for(j)`
// returns module j's wait (rule_readout.hpp: `bool wait(CanFrame&)`); `phase(state, j)` is told before each
// step ("reading_rules", "saving_image") for a status file. A module the plant has failed is asked once per
// request, not three times: it is most likely gone.
template <hal::CanPort Client, class PlantPort, class WaitFor, class Phase>
ModuleReadout read_out_modules(Client& client, const PlantNode<PlantPort>& plant, const ReadoutPlan& plan,
                               WaitFor&& wait_for, Phase&& phase) {
  ModuleReadout out;
  for (int j = 1; j <= plant.modules(); ++j) {
    const auto id = static_cast<std::uint8_t>(j);
    const auto index = static_cast<std::size_t>(j - 1);
    const ModuleView& view = plant.views()[index];
    ReadoutOptions readout;
    if (view.failed) readout.attempts = 1;
    auto wait = wait_for(j);
    ModuleReport report;
    report.module = j;
    phase("reading_rules", j);
    auto rules = read_rule_table(client, id, wait, readout);
    if (rules) {
      report.rules = std::move(rules.value());
    } else {
      report.rules_error = rules.error().message;
    }
    report.stats = module_counters(view, plant.heard()[index]);
    if (plan.save_images) {
      nlohmann::json image = index < plan.image_starts.size()
                                 ? report_detail::image_start_summary(plan.image_starts[index])
                                 : nlohmann::json::object();
      const std::string skipped = plan.save_skipped ? plan.save_skipped(j) : std::string();
      if (!skipped.empty()) {
        image["save_skipped"] = skipped;
      } else {
        phase("saving_image", j);
        // Saved the way a service tool saves: the kSaveRules request over the bus.
        auto saved = service_call(client, protocol::ServiceRequest::save_rules(id), wait, readout);
        if (saved && saved->status == protocol::ServiceError::kOk) {
          image["saved_rules"] = saved->rule;
          auto fill = service_call(client, protocol::ServiceRequest::read_param(id, protocol::ParamId::kWindowFill),
                                   wait, readout);
          image["saved_samples"] = fill && fill->status == protocol::ServiceError::kOk ? nlohmann::json(fill->value)
                                                                                       : nlohmann::json(nullptr);
          ++out.saved;
        } else {
          std::string why = saved ? std::string(protocol::to_string(saved->status)) : saved.error().message;
          const std::string detail = saved && plan.storage_error ? plan.storage_error(j) : std::string();
          if (!detail.empty()) why += ": " + detail;
          image["save_error"] = why;
          ++out.save_failures;
          std::fprintf(stderr, "module %d: image not saved: %s\n", j, why.c_str());
        }
      }
      report.stats["image"] = std::move(image);
    }
    out.modules.push_back(std::move(report));
  }
  return out;
}

// The files of a learning run and its `--progress`, from the first cycle to summary.json.
class RunFiles {
 public:
  // log.csv, trajectory.bin (unless `trajectory` is false) and learning.csv in `out`; `--progress` on stderr
  // when `progress`, over `cycles` periods. `config`, `profile` and `plant` must outlive the RunFiles.
  static Result<RunFiles> open(const std::string& out, const LoadedConfig& config, const app::RobotProfile& profile,
                               Plant& plant, bool trajectory, bool progress, std::uint32_t cycles);

  // Just before the first cycle: the progress display's wall time counts from here.
  void begin_cycles();
  // After PlantNode::end_cycle(): the rows of log.csv and learning.csv, and the progress line.
  void cycle(const CycleResult& c, const std::vector<ModuleView>& views);
  // After the last cycle: ends the progress display.
  void cycles_done();

  nlohmann::json& summary() { return recorder_->summary(); }

  // Adds the run's keys to summary.json (mode, robot, modules, control period, learning metrics, reference
  // speed, module_failures, bus from `bus` (the cycles' traffic), module_stats, and `images` when the plan saved
  // images) and writes the rule files.
  Result<void> report(const RunFacts& facts, const std::vector<FailureEvent>& failures, const hal::BusStats& bus,
                      const ReadoutPlan& plan, const ModuleReadout& readout);
  // Writes summary.json and closes every file; the summary.
  Result<nlohmann::json> finish();

 private:
  RunFiles(std::string out, const LoadedConfig& config, const app::RobotProfile& profile, const Plant& plant,
           std::unique_ptr<RunRecorder> recorder, LearningLog log, double progress_s)
      : out_(std::move(out)), config_(&config), profile_(&profile), plant_(&plant), recorder_(std::move(recorder)),
        log_(std::move(log)), progress_s_(progress_s) {}
  std::string out_;
  const LoadedConfig* config_;
  const app::RobotProfile* profile_;
  const Plant* plant_;
  std::unique_ptr<RunRecorder> recorder_;
  LearningLog log_;
  double progress_s_;  // the run's simulated length for --progress; < 0 without
  std::unique_ptr<LearningProgress> progress_;  // from begin_cycles(), with --progress
};

}  // namespace vertebra::sim::lockstep
