#include "sim_host/trajectory.hpp"

#include <bit>
#include <cerrno>
#include <cstring>
#include <utility>

namespace vertebra::sim {
namespace {

static_assert(std::endian::native == std::endian::little, "trajectory.bin is written in native little-endian order");

template <class T>
void put(std::FILE* file, T value, bool& failed) {
  if (std::fwrite(&value, sizeof value, 1, file) != 1) failed = true;
}

template <class T>
bool get(std::FILE* file, T& value) {
  return std::fread(&value, sizeof value, 1, file) == 1;
}

struct FileCloser {
  std::FILE* file;
  ~FileCloser() {
    if (file != nullptr) std::fclose(file);
  }
};

}  // namespace

Result<TrajectoryWriter> TrajectoryWriter::create(const std::string& path, const Plant& plant, double frame_rate) {
  if (!(frame_rate > 0.0)) return Error{"trajectory frame rate must be positive"};
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) return Error{path + ": cannot create the file: " + std::strerror(errno)};
  TrajectoryWriter writer(file, frame_rate, plant.time());
  bool& failed = writer.failed_;
  if (std::fwrite(kTrajectoryMagic, 1, sizeof kTrajectoryMagic, file) != sizeof kTrajectoryMagic) failed = true;
  put<std::uint32_t>(file, kTrajectoryVersion, failed);
  put<std::uint32_t>(file, static_cast<std::uint32_t>(plant.body_count()), failed);
  put<std::uint32_t>(file, static_cast<std::uint32_t>(plant.shapes().size()), failed);
  put<std::uint32_t>(file, 0, failed);
  put<double>(file, frame_rate, failed);
  put<double>(file, plant.step_size(), failed);
  for (int i = 0; i < plant.body_count(); ++i) {
    const BodyInfo body = plant.body(i);
    char name[kTrajectoryNameSize] = {};
    std::strncpy(name, body.name.c_str(), kTrajectoryNameSize - 1);
    if (std::fwrite(name, 1, sizeof name, file) != sizeof name) failed = true;
    put<double>(file, body.mass, failed);
  }
  for (const BoxShape& shape : plant.shapes()) {
    put<std::uint32_t>(file, static_cast<std::uint32_t>(shape.body), failed);
    put<std::uint32_t>(file, 1, failed);
    for (double v : {shape.size.x, shape.size.y, shape.size.z}) put<float>(file, static_cast<float>(v), failed);
    for (double v : {shape.offset.x, shape.offset.y, shape.offset.z}) put<float>(file, static_cast<float>(v), failed);
    for (double v : {shape.rotation.w, shape.rotation.x, shape.rotation.y, shape.rotation.z}) {
      put<float>(file, static_cast<float>(v), failed);
    }
  }
  if (failed) {
    writer.close();
    return Error{path + ": write error"};
  }
  writer.write_frame(plant);
  return writer;
}

TrajectoryWriter::TrajectoryWriter(std::FILE* file, double frame_rate, double start_time)
    : file_(file), frame_interval_(1.0 / frame_rate), next_frame_(start_time) {}

TrajectoryWriter::TrajectoryWriter(TrajectoryWriter&& other) noexcept
    : file_(std::exchange(other.file_, nullptr)),
      frame_interval_(other.frame_interval_),
      next_frame_(other.next_frame_),
      frames_(other.frames_),
      failed_(other.failed_) {}

TrajectoryWriter& TrajectoryWriter::operator=(TrajectoryWriter&& other) noexcept {
  if (this != &other) {
    close();
    file_ = std::exchange(other.file_, nullptr);
    frame_interval_ = other.frame_interval_;
    next_frame_ = other.next_frame_;
    frames_ = other.frames_;
    failed_ = other.failed_;
  }
  return *this;
}

TrajectoryWriter::~TrajectoryWriter() { close(); }

void TrajectoryWriter::on_step(const Plant& plant) {
  // Half a physics step of slack: frame times fall on the step nearest to k / frame_rate.
  if (plant.time() + plant.step_size() / 2.0 >= next_frame_) write_frame(plant);
}

void TrajectoryWriter::write_frame(const Plant& plant) {
  if (file_ == nullptr) return;
  put<double>(file_, plant.time(), failed_);
  for (int i = 0; i < plant.body_count(); ++i) {
    const Pose pose = plant.body_pose(i);
    const double values[7] = {pose.position.x,    pose.position.y,    pose.position.z,   pose.orientation.w,
                              pose.orientation.x, pose.orientation.y, pose.orientation.z};
    for (double v : values) put<float>(file_, static_cast<float>(v), failed_);
  }
  ++frames_;
  while (next_frame_ <= plant.time() + plant.step_size() / 2.0) next_frame_ += frame_interval_;
}

bool TrajectoryWriter::close() {
  if (file_ == nullptr) return !failed_;
  if (std::fclose(file_) != 0) failed_ = true;
  file_ = nullptr;
  return !failed_;
}

Result<Trajectory> read_trajectory(const std::string& path) {
  FileCloser closer{std::fopen(path.c_str(), "rb")};
  std::FILE* file = closer.file;
  if (file == nullptr) return Error{path + ": cannot open the file: " + std::strerror(errno)};
  char magic[8];
  std::uint32_t version = 0, bodies = 0, shapes = 0, reserved = 0;
  Trajectory t;
  if (std::fread(magic, 1, sizeof magic, file) != sizeof magic || std::memcmp(magic, kTrajectoryMagic, 8) != 0) {
    return Error{path + ": not a Vertebra trajectory (bad magic)"};
  }
  if (!get(file, version) || version != kTrajectoryVersion) {
    return Error{path + ": unsupported trajectory version " + std::to_string(version)};
  }
  if (!get(file, bodies) || !get(file, shapes) || !get(file, reserved) || !get(file, t.frame_rate) ||
      !get(file, t.step) || bodies > 100000 || shapes > 100000) {
    return Error{path + ": truncated or corrupt trajectory header"};
  }
  for (std::uint32_t i = 0; i < bodies; ++i) {
    char name[kTrajectoryNameSize];
    TrajectoryBody body;
    if (std::fread(name, 1, sizeof name, file) != sizeof name || !get(file, body.mass)) {
      return Error{path + ": truncated trajectory header (bodies)"};
    }
    name[kTrajectoryNameSize - 1] = 0;
    body.name = name;
    t.bodies.push_back(body);
  }
  for (std::uint32_t i = 0; i < shapes; ++i) {
    TrajectoryShape shape;
    bool ok = get(file, shape.body) && get(file, shape.kind);
    for (float& v : shape.size) ok = ok && get(file, v);
    for (float& v : shape.offset) ok = ok && get(file, v);
    for (float& v : shape.rotation) ok = ok && get(file, v);
    if (!ok || shape.body >= bodies) return Error{path + ": truncated or corrupt trajectory header (shapes)"};
    t.shapes.push_back(shape);
  }
  for (;;) {
    TrajectoryFrame frame;
    if (!get(file, frame.t)) break;
    for (std::uint32_t i = 0; i < bodies; ++i) {
      float v[7];
      if (std::fread(v, sizeof(float), 7, file) != 7) {
        return Error{path + ": truncated frame " + std::to_string(t.frames.size())};
      }
      const auto d = [&v](int k) { return static_cast<double>(v[k]); };  // the file's floats, exactly
      frame.poses.push_back({{d(0), d(1), d(2)}, {d(3), d(4), d(5), d(6)}});
    }
    t.frames.push_back(std::move(frame));
  }
  return t;
}

}  // namespace vertebra::sim
