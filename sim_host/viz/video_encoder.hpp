// H.264 video in an MP4 file, through ffmpeg's libraries (libavformat, libavcodec with libx264, libswscale).
// Frames are RGBA Images of one size, at a fixed frame rate; the encoder runs on one thread so that the same
// frames always give the same file.
#pragma once

#include <memory>
#include <string>

#include "sim_host/result.hpp"
#include "sim_host/viz/image.hpp"

namespace vertebra::viz {

class VideoEncoder {
 public:
  // Width and height must be even (H.264's 4:2:0 colour planes are half size); an Error names the file.
  static sim::Result<std::unique_ptr<VideoEncoder>> open(const std::string& path, int width, int height, int fps);
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  sim::Result<void> add(const Image& frame);
  // Flushes the encoder and writes the MP4's index; the file is complete only after this.
  sim::Result<void> finish();
  long frames() const { return frames_; }

 private:
  VideoEncoder() = default;
  sim::Result<void> drain(bool flushing);
  struct Av;
  std::unique_ptr<Av> av_;
  std::string path_;
  long frames_ = 0;
  bool finished_ = false;
};

}  // namespace vertebra::viz
