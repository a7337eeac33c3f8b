#include "sim_host/cli/live_view.hpp"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "sim_host/goal.hpp"
#include "sim_host/lockstep/plant_node.hpp"
#include "sim_host/plant.hpp"
#include "sim_host/viz/viewer.hpp"

namespace vertebra::sim::cli {
namespace {

using Clock = std::chrono::steady_clock;

sim::TrajectoryFrame frame_of(const Plant& plant) {
  sim::TrajectoryFrame f;
  f.t = plant.time();
  for (int b = 0; b < plant.body_count(); ++b) f.poses.push_back(plant.body_pose(b));
  return f;
}

// What the runner's thread hands to the viewer's: everything since the viewer last took it, under one lock.
class LiveFeed final : public lockstep::RunObserver, public viz::LiveSource {
 public:
  void started(const Plant& plant, const Mission& mission) override {
    std::lock_guard lock(mutex_);
    header_.frame_rate = 0.0;  // one frame a control period: set from the first period
    header_.step = plant.step_size();
    for (int b = 0; b < plant.body_count(); ++b) header_.bodies.push_back({plant.body(b).name, plant.body(b).mass});
    for (const BoxShape& s : plant.shapes()) {
      sim::TrajectoryShape shape;
      shape.body = static_cast<std::uint32_t>(s.body);
      const double v[10] = {s.size.x, s.size.y, s.size.z, s.offset.x, s.offset.y, s.offset.z,
                            s.rotation.w, s.rotation.x, s.rotation.y, s.rotation.z};
      for (int i = 0; i < 3; ++i) {
        shape.size[i] = static_cast<float>(v[i]);
        shape.offset[i] = static_cast<float>(v[3 + i]);
      }
      for (int i = 0; i < 4; ++i) shape.rotation[i] = static_cast<float>(v[6 + i]);
      header_.shapes.push_back(shape);
    }
    const WorldGoal g = resolve_goal(mission.goal, plant.com(), plant.heading());
    goal_.kind = g.kind == Goal::Kind::kPoint ? viz::GoalMark::Kind::kPoint : viz::GoalMark::Kind::kDirection;
    goal_.direction = g.direction;
    goal_.point = g.point;
    goal_.radius_m = kGoalReachedRadiusM;
    frames_.push_back(frame_of(plant));
    have_header_ = true;
    pace_sim0_ = plant.time();
    pace_wall0_ = Clock::now();
  }

  // Comes just before cycle(): held until cycle() gives it its time.
  void decisions(const std::vector<std::string>& rules) override {
    std::lock_guard lock(mutex_);
    next_rules_ = rules;
  }

  void cycle(const Plant& plant, const lockstep::CycleResult& c, const std::vector<lockstep::ModuleView>& views) override {
    std::unique_lock lock(mutex_);
    frames_.push_back(frame_of(plant));
    decision_t_.push_back(c.step.time);
    decision_rules_.push_back(std::move(next_rules_));
    next_rules_.clear();
    period_ = c.step.period;
    log_.push_back({c.step.time, c.step.com.x, c.step.com.y, c.step.com.z, c.step.reward_mps, c.step.heading_speed_mps});
    std::vector<double> row = {c.step.time, 0.0, 0.0, 0.0};
    double randoms = 0.0;
    for (const lockstep::ModuleView& v : views) {
      row[1] += v.common_rules / static_cast<double>(std::max<std::size_t>(1, views.size()));
      row[2] += v.specific_rules;
      randoms += v.random_output ? 1.0 : 0.0;
      row.push_back(v.output);
      row.push_back(v.random_output ? 1.0 : 0.0);
    }
    row[3] = randoms / static_cast<double>(std::max<std::size_t>(1, views.size()));
    modules_ = views.size();
    learning_.push_back(std::move(row));
    // Pacing: simulated time may run ahead of the wall clock by the playback speed, no more.
    while (viewing_) {
      const double wall = std::chrono::duration<double>(Clock::now() - pace_wall0_).count();
      const double ahead = (plant.time() - pace_sim0_) - wall * speed_;
      if (ahead <= 0.0) break;
      woken_.wait_for(lock, std::chrono::duration<double>(std::min(ahead / speed_, 0.05)));
    }
  }

  bool update(viz::RunData& run) override {
    std::lock_guard lock(mutex_);
    if (!have_header_) return false;
    if (!run.trajectory) {
      run.trajectory = header_;
      run.goal = goal_;
      run.log.columns = {"t", "com_x", "com_y", "com_z", "speed_mps", "heading_speed_mps"};
    }
    if (run.learning.columns.empty() && modules_ > 0) {
      run.learning.columns = {"t", "common_rules", "specific_rules", "random_share"};
      for (std::size_t m = 1; m <= modules_; ++m) {
        run.learning.columns.push_back("m" + std::to_string(m) + "_output");
        run.learning.columns.push_back("m" + std::to_string(m) + "_random");
      }
    }
    const bool any = !frames_.empty() || !log_.empty();
    if (period_ > 0.0) {
      run.period = period_;
      run.trajectory->frame_rate = 1.0 / period_;
    }
    for (auto& f : frames_) run.trajectory->frames.push_back(std::move(f));
    for (auto& r : log_) run.log.rows.push_back(std::move(r));
    for (auto& r : learning_) run.learning.rows.push_back(std::move(r));
    for (double t : decision_t_) run.decisions.t.push_back(t);
    for (auto& r : decision_rules_) run.decisions.rules.push_back(std::move(r));
    decision_t_.clear();
    decision_rules_.clear();
    frames_.clear();
    log_.clear();
    learning_.clear();
    return any;
  }

  void set_speed(double speed) override {
    std::lock_guard lock(mutex_);
    if (speed == speed_) return;
    // Restart the pacing clock from where the run is, so that a new speed does not make it catch up or stall.
    const double wall = std::chrono::duration<double>(Clock::now() - pace_wall0_).count();
    pace_sim0_ += wall * speed_;
    pace_wall0_ = Clock::now();
    speed_ = std::max(speed, 0.01);
    woken_.notify_all();
  }

  bool finished() const override {
    std::lock_guard lock(mutex_);
    return finished_;
  }

  void stop_viewing() {
    std::lock_guard lock(mutex_);
    viewing_ = false;
    woken_.notify_all();
  }

  void mark_finished() {
    std::lock_guard lock(mutex_);
    finished_ = true;
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable woken_;
  bool have_header_ = false;
  sim::Trajectory header_;
  viz::GoalMark goal_;
  std::vector<sim::TrajectoryFrame> frames_;
  std::vector<std::vector<double>> log_, learning_;
  std::vector<std::string> next_rules_;
  std::vector<double> decision_t_;
  std::vector<std::vector<std::string>> decision_rules_;
  std::size_t modules_ = 0;
  double period_ = 0.0;
  bool viewing_ = true;
  bool finished_ = false;
  double speed_ = 1.0;
  double pace_sim0_ = 0.0;
  Clock::time_point pace_wall0_ = Clock::now();
};

}  // namespace

bool viewer_built() { return true; }

void learn_with_view(const std::string& out_dir, const std::function<void(lockstep::RunObserver*)>& learn, long frames,
                     const std::string& screenshot) {
  LiveFeed feed;
  std::exception_ptr failure;
  std::thread runner([&] {
    try {
      learn(&feed);
    } catch (...) {
      failure = std::current_exception();
    }
    feed.mark_finished();
  });
  viz::SceneSource source;
  source.data().dir = out_dir;
  viz::ViewerOptions options;
  options.title = "vertebra learn " + out_dir;
  options.camera = viz::CameraMode::kFollow;
  options.frames = frames;
  options.screenshot = screenshot;
  const auto viewed = viz::run_viewer(source, options, &feed);
  feed.stop_viewing();
  if (!viewed) std::fprintf(stderr, "learn --view: %s; the run goes on without a view\n", viewed.error().message.c_str());
  runner.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace vertebra::sim::cli
