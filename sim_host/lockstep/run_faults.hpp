// The faults `vertebra learn` injects into an in-process run (docs/robustness.md), besides the body's
// (plant_faults.hpp):
//   - a module's node stops (LearnOptions::kills) and, with a revive, starts again later as after a power cycle:
//     its node is initialised afresh (its learner empty, or restored from its image with --images) and its CAN
//     endpoints were off the bus meanwhile, so it comes back with empty receive queues;
//   - frame loss and jitter on the bus: every copy of a frame delivered to a module node is lost with
//     probability `frame_loss`, and otherwise delayed by a uniform random time in [0, jitter_s]. The plant's own
//     endpoint and the joints' (which stand for the module's servo and encoder) are not touched.
// Seeded from the run's seed: the same seed gives the same losses and delays. With no fault set nothing here
// acts, and the run is the same as without it.
#pragma once

#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hal/host/clocks.hpp"
#include "hal/host/frame_faults.hpp"
#include "hal/host/in_process_bus.hpp"
#include "sim_host/lockstep/plant_faults.hpp"
#include "sim_host/result.hpp"

namespace vertebra::sim::lockstep {

struct ModuleKill;

// A stopped module's node starts again at `time_s`.
struct ModuleRevive {
  int module = 0;
  double time_s = 0.0;
};

struct FaultOptions {
  std::vector<ModuleRevive> revives;
  std::vector<MotorStick> sticks;
  double frame_loss = 0.0;       // probability, 0..1 (below 1)
  double jitter_s = 0.0;         // s, at most the control period
  double sensor_noise_sd = 0.0;  // rad, the SD of the noise on every joint angle SENSOR carries
  // The message types frame loss and jitter act on: bit (1 << protocol::MessageType) each; all by default. Fewer
  // types tell which frames' loss costs what (docs/robustness.md).
  std::uint32_t faulty_types = kAllFrameTypes;
  static constexpr std::uint32_t kAllFrameTypes = 0xFFFFFFFFu;
  bool any() const {
    return !revives.empty() || !sticks.empty() || frame_loss > 0.0 || jitter_s > 0.0 || sensor_noise_sd > 0.0;
  }
};

// Checks the faults against the robot (modules 1..modules, times >= 0, the revive after a kill of the same
// module, loss in [0, 1), jitter in [0, period)); the error names the fault and what is wrong.
Result<void> check_faults(const FaultOptions& faults, const std::vector<ModuleKill>& kills, int modules,
                          double period);

// --faulty-frames: a comma-separated list of message types (sync, reward, sensor, motor, sample, service_request,
// service_response, status), as a FaultOptions::faulty_types mask; the error names a word it does not know.
Result<std::uint32_t> parse_frame_types(const std::string& text);
// The names of the types in `mask`, for summary.json.
std::vector<std::string> frame_type_names(std::uint32_t mask);

// Whether module `module`'s node runs at simulated time `t`: not after its latest kill unless revived since.
bool node_runs(int module, double t, const std::vector<ModuleKill>& kills, const std::vector<ModuleRevive>& revives);

// Frame loss and jitter on deliveries to the module nodes' endpoints.
class BusFaults : public hal::DeliveryFault {
 public:
  BusFaults(double loss, double jitter_s, std::uint64_t seed, const hal::ManualClock& clock,
            std::uint32_t types = FaultOptions::kAllFrameTypes)
      : draw_(loss, static_cast<std::uint64_t>(jitter_s * 1e6 + 0.5), types, seed ^ 0xB05F4A17D00Dull),
        clock_(clock) {}

  bool any() const { return draw_.any(); }
  // Endpoint `index` is a module node's: its deliveries are subject to the faults.
  void cover(std::size_t index);

  std::uint64_t now_us() const override { return clock_.now_us(); }
  std::optional<std::uint64_t> due_us(const hal::CanFrame& frame, std::size_t sender, std::size_t receiver) override;

  const hal::FrameFaultCounters& counters() const { return draw_.counters(); }
  std::uint64_t offered() const { return counters().offered; }
  std::uint64_t dropped() const { return counters().dropped; }
  std::uint64_t delayed() const { return counters().delayed; }
  std::uint64_t delay_sum_us() const { return counters().delay_sum_us; }
  std::uint64_t max_delay_us() const { return counters().max_delay_us; }

 private:
  hal::FrameFaults draw_;  // the draw `vertebra node --frame-loss/--jitter` makes too (hal/host/frame_faults.hpp)
  const hal::ManualClock& clock_;
  std::vector<bool> covered_;
};

// summary.json's "faults"."bus": the loss and jitter asked for and what was injected (summed over the nodes for a
// SocketCAN run, docs/robustness.md).
nlohmann::json bus_fault_summary(const FaultOptions& faults, const hal::FrameFaultCounters& counters);

// summary.json's "faults": what was asked for and what was injected (bus: copies offered, dropped, delayed).
nlohmann::json faults_summary(const FaultOptions& faults, const std::vector<ModuleKill>& kills,
                              const BusFaults& bus, const PlantFaults& plant);

}  // namespace vertebra::sim::lockstep
