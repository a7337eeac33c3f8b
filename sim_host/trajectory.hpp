// trajectory.bin: every body's pose per rendered frame, for a viewer or a video renderer to replay.
//
// Format, version 1. All numbers little-endian; u32 = uint32, f32 = IEEE float, f64 = IEEE double.
//   header
//     char[8]  magic "VTRAJ\0\0\0"
//     u32      version (1)
//     u32      body_count B
//     u32      shape_count S
//     u32      reserved (0)
//     f64      frame_rate (frames per simulated second requested)
//     f64      physics step (s)
//     B times: char[24] name (NUL-padded), f64 mass (kg)
//     S times: u32 body index, u32 kind (1 = box), f32 size[3] (full edge lengths, m),
//              f32 offset[3] (box centre in the body frame, m), f32 rotation[4] (w, x, y, z, in the body frame)
//   frames, until the end of the file (so a partial run is still readable)
//     f64      t (simulated s)
//     B times: f32 position[3] (world, m), f32 orientation[4] (unit quaternion w, x, y, z, body to world)
// World frame: z up, the ground is z = 0, the robot starts heading +x.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "sim_host/plant.hpp"
#include "sim_host/result.hpp"

namespace vertebra::sim {

inline constexpr char kTrajectoryMagic[8] = {'V', 'T', 'R', 'A', 'J', 0, 0, 0};
inline constexpr std::uint32_t kTrajectoryVersion = 1;
inline constexpr std::size_t kTrajectoryNameSize = 24;

class TrajectoryWriter {
 public:
  // Creates `path` and writes the header for `plant`'s bodies and shapes.
  static Result<TrajectoryWriter> create(const std::string& path, const Plant& plant, double frame_rate);
  TrajectoryWriter(TrajectoryWriter&& other) noexcept;
  TrajectoryWriter& operator=(TrajectoryWriter&& other) noexcept;
  TrajectoryWriter(const TrajectoryWriter&) = delete;
  TrajectoryWriter& operator=(const TrajectoryWriter&) = delete;
  ~TrajectoryWriter();

  // Writes a frame when the plant's time has reached the next frame time (call after every physics step).
  void on_step(const Plant& plant);
  void write_frame(const Plant& plant);
  std::size_t frames() const { return frames_; }
  // Flushes and closes; false on a write error.
  bool close();

 private:
  TrajectoryWriter(std::FILE* file, double frame_rate, double start_time);
  std::FILE* file_ = nullptr;
  double frame_interval_ = 0.0;
  double next_frame_ = 0.0;
  std::size_t frames_ = 0;
  bool failed_ = false;
};

struct TrajectoryBody {
  std::string name;
  double mass = 0.0;
};

struct TrajectoryShape {
  std::uint32_t body = 0;
  std::uint32_t kind = 1;
  float size[3] = {};
  float offset[3] = {};
  float rotation[4] = {1, 0, 0, 0};
};

struct TrajectoryFrame {
  double t = 0.0;
  std::vector<Pose> poses;  // one per body
};

struct Trajectory {
  double frame_rate = 0.0;
  double step = 0.0;
  std::vector<TrajectoryBody> bodies;
  std::vector<TrajectoryShape> shapes;
  std::vector<TrajectoryFrame> frames;
};

// Reads a whole trajectory file; a bad magic, version or truncated header is an Error naming the file.
Result<Trajectory> read_trajectory(const std::string& path);

}  // namespace vertebra::sim
