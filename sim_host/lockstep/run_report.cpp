#include "sim_host/lockstep/run_report.hpp"

#include <cstdio>
#include <string>

#include "sim_host/lockstep/profile_config.hpp"
#include "sim_host/lockstep/rule_text.hpp"

namespace vertebra::sim::lockstep {

ReferenceLookup load_run_reference(const LoadedConfig& config) {
  auto ref = load_reference_speed(default_reference_speeds_path(config.robot), config.robot);
  if (!ref) {
    std::fprintf(stderr, "no reference speed: %s\n", ref.error().message.c_str());
    return {std::nullopt, ref.error().message};
  }
  return ref.value();
}

nlohmann::json bus_summary(const hal::BusStats& stats, double seconds) {
  nlohmann::json by_type = nlohmann::json::object();
  for (std::uint8_t t = 0; t < protocol::kMessageTypeCount; ++t) {
    const auto type = static_cast<protocol::MessageType>(t);
    by_type[protocol::to_string(type)] = stats.frames_of(type);
  }
  return {{"seconds", seconds},
          {"frames", stats.frames},
          {"frames_by_type", by_type},
          {"frames_per_s", seconds > 0 ? static_cast<double>(stats.frames) / seconds : 0.0},
          {"bits_worst_case", stats.bits},
          {"load_500kbit", stats.load(seconds, 500000)},
          {"load_1mbit", stats.load(seconds, 1000000)}};
}

nlohmann::json module_counters(const ModuleView& view, const ModuleHeard& heard) {
  // A counter of a page never heard is null, so that every run has the same keys whatever its length.
  const auto field = [](const auto& page, auto member) {
    return page ? nlohmann::json((*page).*member) : nlohmann::json(nullptr);
  };
  const auto& f = heard.frame_errors;
  const auto& l = heard.learning_errors;
  const auto& io = heard.io_errors;
  const auto& live = heard.liveness;
  const auto& role = heard.role_and_joint;
  const auto& lost = heard.lost_frames;
  const auto& mended = heard.mended_frames;
  return {{"common_rules", view.common_rules},
          {"specific_rules", view.specific_rules},
          {"failed", view.failed},
          {"decisions", heard.samples},
          {"random_decisions", heard.random_samples},
          {"malformed_frames", field(f, &protocol::StatusFrameErrors::malformed_frames)},
          {"unknown_frames", field(f, &protocol::StatusFrameErrors::unknown_frames)},
          {"receive_overruns", field(f, &protocol::StatusFrameErrors::receive_overruns)},
          {"missing_rewards", field(l, &protocol::StatusLearningErrors::missing_rewards)},
          {"missing_samples", field(l, &protocol::StatusLearningErrors::missing_samples)},
          {"table_overflows", field(l, &protocol::StatusLearningErrors::table_overflows)},
          {"send_failures", field(io, &protocol::StatusIoErrors::send_failures)},
          {"storage_errors", field(io, &protocol::StatusIoErrors::storage_errors)},
          {"late_frames", field(io, &protocol::StatusIoErrors::late_frames)},
          {"peers_lost", field(live, &protocol::StatusLiveness::peers_lost)},
          {"peers_back", field(live, &protocol::StatusLiveness::peers_back)},
          {"rewirings", field(live, &protocol::StatusLiveness::rewirings)},
          {"feeder_module", field(live, &protocol::StatusLiveness::feeder_module)},
          {"plays_head", field(live, &protocol::StatusLiveness::plays_head)},
          {"role_changes", field(role, &protocol::StatusRoleAndJoint::role_changes)},
          {"role_refusals", field(role, &protocol::StatusRoleAndJoint::role_refusals)},
          {"joint_stalls", field(role, &protocol::StatusRoleAndJoint::joint_stalls)},
          {"implied_syncs", field(lost, &protocol::StatusLostFrames::implied_syncs)},
          {"missing_sensors", field(lost, &protocol::StatusLostFrames::missing_sensors)},
          {"estimated_phases", field(lost, &protocol::StatusLostFrames::estimated_phases)},
          {"mended_samples", field(mended, &protocol::StatusMendedFrames::mended_samples)},
          {"mended_rewards", field(mended, &protocol::StatusMendedFrames::mended_rewards)},
          {"gapped_horizons", field(mended, &protocol::StatusMendedFrames::gapped_horizons)}};
}

namespace report_detail {
nlohmann::json image_start_summary(const ImageStart& start) {
  nlohmann::json j = {{"file", start.file},
                      {"restored", start.restored},
                      {"restored_rules", start.restored_rules},
                      {"restored_samples", start.restored_samples}};
  if (!start.restore_error.empty()) j["restore_error"] = start.restore_error;
  if (!start.moved_aside.empty()) j["moved_aside"] = start.moved_aside;
  return j;
}
}  // namespace report_detail

Result<RunFiles> RunFiles::open(const std::string& out, const LoadedConfig& config, const app::RobotProfile& profile,
                                Plant& plant, bool trajectory, bool progress, std::uint32_t cycles) {
  RecorderOptions rec_options;
  rec_options.trajectory = trajectory;
  auto recorder = RunRecorder::open(out, plant, rec_options);
  if (!recorder) return recorder.error();
  LearningStart learning_start;
  learning_start.period = config.robot.control.period;
  learning_start.com = plant.com();
  const ReferenceLookup reference = load_run_reference(config);
  learning_start.reference = reference.reference;
  learning_start.no_reference_because = reference.why_none;
  auto log = LearningLog::open(out, profile.modules, learning_start);
  if (!log) return log.error();
  const double total_s = static_cast<double>(cycles) * config.robot.control.period;
  return RunFiles(out, config, profile, plant, std::move(recorder.value()), std::move(log.value()),
                  progress ? total_s : -1.0);
}

void RunFiles::begin_cycles() {
  if (progress_s_ >= 0.0) progress_ = std::make_unique<LearningProgress>(progress_s_, config_->robot.control.period);
}

void RunFiles::cycle(const CycleResult& c, const std::vector<ModuleView>& views) {
  recorder_->record(c.step);
  log_.row(c.step.time, c, views);
  if (progress_) progress_->cycle(c.step.time, recorder_->net_progress(kRunningWindowS), views);
}

void RunFiles::cycles_done() {
  if (progress_) progress_->finish();
}

Result<void> RunFiles::report(const RunFacts& facts, const std::vector<FailureEvent>& failures,
                              const hal::BusStats& bus, const ReadoutPlan& plan, const ModuleReadout& readout) {
  const double period = config_->robot.control.period;
  const double seconds = static_cast<double>(facts.cycles) * period;
  nlohmann::json& summary = recorder_->summary();
  summary["mode"] = facts.mode;
  summary["robot"] = config_->robot.name();
  summary["modules"] = profile_->modules;
  summary["control_period_s"] = period;
  summary["command_line"] = facts.command_line;
  summary["profile"] = profile_summary(*profile_);
  Result<void> finished = log_.finish(summary, plant_->body_length(), recorder_->net_progress());
  if (!finished) return finished.error();

  nlohmann::json failed = nlohmann::json::array();
  for (const FailureEvent& f : failures) {
    failed.push_back({{"module", f.module}, {"cycle", f.cycle}, {"time_s", f.time}, {"recovered", f.recovered}});
  }
  summary["module_failures"] = failed;
  summary["bus"] = bus_summary(bus, seconds);

  const float scale = app::RobotProfile::reward_scale();
  nlohmann::json per_module = nlohmann::json::array();
  for (const ModuleReport& m : readout.modules) {
    nlohmann::json entry = {{"module", m.module}};
    entry.update(m.stats);
    if (m.rules_error) {
      std::fprintf(stderr, "no rule file for module %d: %s\n", m.module, m.rules_error->c_str());
      entry["rules_error"] = *m.rules_error;
    } else {
      const std::vector<std::string> lines = format_rule_records(m.rules, scale);
      auto written = write_rule_file(out_, m.module, lines);
      if (!written) return written.error();
      entry["rule_table_size"] = m.rules.size();
      entry["laws"] = lines.size();
    }
    per_module.push_back(std::move(entry));
  }
  summary["module_stats"] = per_module;

  if (plan.save_images) {
    nlohmann::json images = {{"saved", readout.saved}, {"save_failures", readout.save_failures}};
    if (!plan.image_starts.empty()) {
      int restored = 0;
      int moved_aside = 0;
      for (const ImageStart& s : plan.image_starts) {
        restored += s.restored ? 1 : 0;
        moved_aside += s.moved_aside.empty() ? 0 : 1;
      }
      images["dir"] = plan.images_dir;
      images["restored"] = restored;
      images["moved_aside"] = moved_aside;
    }
    summary["images"] = std::move(images);
  }
  return {};
}

Result<nlohmann::json> RunFiles::finish() {
  Result<void> closed = recorder_->finish();
  if (!closed) return closed.error();
  return recorder_->summary_now();
}

}  // namespace vertebra::sim::lockstep
