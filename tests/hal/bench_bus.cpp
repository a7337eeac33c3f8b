// Benchmarks (not tests): codec speed and one full control cycle's traffic on the in-process bus.
// Build in Release and run: bench_protocol_bus --benchmark_min_time=0.2
#include <benchmark/benchmark.h>

#include <cstdint>
#include <vector>

#include "hal/host/in_process_bus.hpp"
#include "hal/host/simulated_joint_io.hpp"
#include "protocol/codec.hpp"

namespace vertebra {
namespace {

void BM_EncodeSample(benchmark::State& state) {
  protocol::Sample sample;
  sample.node = 3;
  sample.output = 2;
  sample.inputs = {1, 2, protocol::kAbsentLevel, 4};
  protocol::CanFrame frame;
  for (auto _ : state) {
    sample.cycle = static_cast<std::uint16_t>(sample.cycle + 1);
    benchmark::DoNotOptimize(protocol::encode(sample, frame));
    benchmark::DoNotOptimize(frame);
  }
}
BENCHMARK(BM_EncodeSample);

void BM_DecodeSample(benchmark::State& state) {
  protocol::Sample sample;
  sample.node = 3;
  protocol::CanFrame frame;
  (void)protocol::encode(sample, frame);
  protocol::Sample out;
  for (auto _ : state) {
    benchmark::DoNotOptimize(protocol::decode(frame, out));
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_DecodeSample);

void BM_Classify(benchmark::State& state) {
  std::uint32_t id = 0;
  for (auto _ : state) {
    id = (id + 37) & 0x7FF;
    benchmark::DoNotOptimize(protocol::classify(id));
  }
}
BENCHMARK(BM_Classify);

// One control cycle with N modules: the plant sends SYNC, N SENSORs and REWARD; every module's joint reads
// its SENSOR and sends MOTOR; every module sends SAMPLE and drains its port (SYNC, REWARD, N-1 SAMPLEs).
void BM_BusCycle(benchmark::State& state) {
  const auto modules = static_cast<std::uint8_t>(state.range(0));
  hal::InProcessBus bus;
  hal::InProcessPort& plant = bus.attach(4 * modules + 8);
  const hal::CanFilter motors{protocol::type_filter_id(protocol::MessageType::kMotor), protocol::kFunctionMask};
  if (!plant.set_filters(&motors, 1)) {
    state.SkipWithError("the plant's port refused its filter");
    return;
  }
  std::vector<hal::InProcessPort*> apps;
  std::vector<hal::SimulatedJointIo<hal::InProcessPort>> joints;
  const hal::CanFilter app_filters[3] = {
      {protocol::type_filter_id(protocol::MessageType::kSync), protocol::kFunctionMask},
      {protocol::type_filter_id(protocol::MessageType::kReward), protocol::kFunctionMask},
      {protocol::type_filter_id(protocol::MessageType::kSample), protocol::kFunctionMask}};
  for (std::uint8_t j = 1; j <= modules; ++j) {
    apps.push_back(&bus.attach(2 * modules + 8));
    if (!apps.back()->set_filters(app_filters, 3)) {
      state.SkipWithError("a module's port refused its filters");
      return;
    }
    joints.push_back(hal::attach_simulated_joint(bus, j));
  }
  std::uint32_t cycle = 0;
  protocol::CanFrame frame;
  for (auto _ : state) {
    ++cycle;
    (void)protocol::encode(protocol::Sync{cycle, false, true}, frame);
    plant.send(frame);
    for (std::uint8_t j = 1; j <= modules; ++j) {
      (void)protocol::encode(protocol::Sensor{j, protocol::cycle_low(cycle), 100, -100}, frame);
      plant.send(frame);
    }
    (void)protocol::encode(protocol::Reward{cycle - 1, 1234}, frame);
    plant.send(frame);
    for (std::uint8_t j = 1; j <= modules; ++j) {
      const hal::JointReading reading = joints[j - 1u].read();
      joints[j - 1u].set_targets({reading.horizontal, reading.vertical}, cycle);
      protocol::Sample sample;
      sample.node = j;
      sample.cycle = protocol::cycle_low(cycle);
      (void)protocol::encode(sample, frame);
      apps[j - 1u]->send(frame);
    }
    for (hal::InProcessPort* app : apps) {
      while (app->receive(frame)) benchmark::DoNotOptimize(frame);
    }
    while (plant.receive(frame)) benchmark::DoNotOptimize(frame);
  }
  state.counters["frames_per_cycle"] =
      static_cast<double>(bus.stats().frames) / static_cast<double>(state.iterations());
  state.counters["bits_per_cycle"] = static_cast<double>(bus.stats().bits) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_BusCycle)->Arg(5)->Arg(6)->Arg(24);

}  // namespace
}  // namespace vertebra

BENCHMARK_MAIN();
