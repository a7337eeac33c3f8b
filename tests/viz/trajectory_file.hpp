// Writes trajectory.bin files by hand for the renderer tests: a straight row of boxes that slides along +x at a
// fixed speed, in the format sim_host/trajectory.hpp documents.
#pragma once

#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>

namespace vertebra::viz::test {

struct Row {
  int boxes = 6;
  float length = 0.10f, width = 0.05f, height = 0.04f, gap = 0.005f;
  double seconds = 2.0, frame_rate = 30.0, speed = 0.1;  // m/s along +x
};

// The centre of box `i` (0 = the head, at the front) at time t.
inline void row_box_centre(const Row& row, int i, double t, float out[3]) {
  out[0] = static_cast<float>(row.speed * t) - static_cast<float>(i) * (row.length + row.gap);
  out[1] = 0.0f;
  out[2] = row.height / 2.0f;
}

inline void write_row_trajectory(const std::string& path, const Row& row) {
  std::ofstream out(path, std::ios::binary);
  const auto put = [&out](const auto& v) { out.write(reinterpret_cast<const char*>(&v), sizeof v); };
  out.write("VTRAJ\0\0\0", 8);
  put(std::uint32_t{1});
  put(static_cast<std::uint32_t>(row.boxes));
  put(static_cast<std::uint32_t>(row.boxes));
  put(std::uint32_t{0});
  put(row.frame_rate);
  put(0.002);
  for (int i = 0; i < row.boxes; ++i) {
    char name[24] = {};
    std::snprintf(name, sizeof name, "segment%d", i);
    out.write(name, sizeof name);
    put(0.2);
  }
  for (int i = 0; i < row.boxes; ++i) {
    put(static_cast<std::uint32_t>(i));
    put(std::uint32_t{1});
    for (float v : {row.length, row.width, row.height, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f}) put(v);
  }
  const int frames = static_cast<int>(row.seconds * row.frame_rate) + 1;
  for (int f = 0; f < frames; ++f) {
    const double t = f / row.frame_rate;
    put(t);
    for (int i = 0; i < row.boxes; ++i) {
      float c[3];
      row_box_centre(row, i, t, c);
      for (float v : {c[0], c[1], c[2], 1.0f, 0.0f, 0.0f, 0.0f}) put(v);
    }
  }
}

}  // namespace vertebra::viz::test
