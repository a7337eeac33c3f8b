#include "sim_host/viz/video_encoder.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/log.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

namespace vertebra::viz {
namespace {

std::string av_message(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof text);
  return text;
}

}  // namespace

struct VideoEncoder::Av {
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  SwsContext* scale = nullptr;
  bool file_open = false;
  ~Av() {
    sws_freeContext(scale);
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&codec);
    if (format != nullptr) {
      if (file_open) avio_closep(&format->pb);
      avformat_free_context(format);
    }
  }
};

sim::Result<std::unique_ptr<VideoEncoder>> VideoEncoder::open(const std::string& path, int width, int height, int fps) {
  if (width <= 0 || height <= 0 || width % 2 != 0 || height % 2 != 0) {
    return sim::Error{path + ": H.264 needs an even width and height, not " + std::to_string(width) + " x " +
                      std::to_string(height)};
  }
  av_log_set_level(AV_LOG_ERROR);  // libx264's statistics on every run are noise on the terminal
  std::unique_ptr<VideoEncoder> e(new VideoEncoder());
  e->path_ = path;
  e->av_ = std::make_unique<Av>();
  Av& av = *e->av_;
  if (avformat_alloc_output_context2(&av.format, av_guess_format("mp4", nullptr, nullptr), nullptr, path.c_str()) < 0 ||
      av.format == nullptr) {
    return sim::Error{path + ": ffmpeg's libavformat has no MP4 muxer"};
  }
  const AVCodec* codec = avcodec_find_encoder_by_name("libx264");
  if (codec == nullptr) codec = avcodec_find_encoder(AV_CODEC_ID_H264);
  if (codec == nullptr) return sim::Error{path + ": ffmpeg's libavcodec has no H.264 encoder (libx264)"};
  av.stream = avformat_new_stream(av.format, nullptr);
  av.codec = avcodec_alloc_context3(codec);
  if (av.stream == nullptr || av.codec == nullptr) return sim::Error{path + ": out of memory opening the encoder"};
  av.codec->width = width;
  av.codec->height = height;
  av.codec->time_base = AVRational{1, fps};
  av.codec->framerate = AVRational{fps, 1};
  av.codec->pix_fmt = AV_PIX_FMT_YUV420P;
  av.codec->gop_size = 2 * fps;
  av.codec->thread_count = 1;
  if (av.format->oformat->flags & AVFMT_GLOBALHEADER) av.codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  av_opt_set(av.codec->priv_data, "preset", "fast", 0);
  av_opt_set(av.codec->priv_data, "crf", "23", 0);
  if (const int r = avcodec_open2(av.codec, codec, nullptr); r < 0) {
    return sim::Error{path + ": cannot open the H.264 encoder: " + av_message(r)};
  }
  av.stream->time_base = av.codec->time_base;
  av.stream->avg_frame_rate = av.codec->framerate;
  if (const int r = avcodec_parameters_from_context(av.stream->codecpar, av.codec); r < 0) {
    return sim::Error{path + ": " + av_message(r)};
  }
  if (const int r = avio_open(&av.format->pb, path.c_str(), AVIO_FLAG_WRITE); r < 0) {
    return sim::Error{path + ": cannot create the file: " + av_message(r)};
  }
  av.file_open = true;
  if (const int r = avformat_write_header(av.format, nullptr); r < 0) {
    return sim::Error{path + ": cannot write the MP4 header: " + av_message(r)};
  }
  av.frame = av_frame_alloc();
  av.packet = av_packet_alloc();
  if (av.frame == nullptr || av.packet == nullptr) return sim::Error{path + ": out of memory opening the encoder"};
  av.frame->format = AV_PIX_FMT_YUV420P;
  av.frame->width = width;
  av.frame->height = height;
  if (const int r = av_frame_get_buffer(av.frame, 0); r < 0) return sim::Error{path + ": " + av_message(r)};
  av.scale = sws_getContext(width, height, AV_PIX_FMT_RGBA, width, height, AV_PIX_FMT_YUV420P, SWS_BILINEAR, nullptr,
                            nullptr, nullptr);
  if (av.scale == nullptr) return sim::Error{path + ": libswscale cannot convert RGBA to YUV 4:2:0"};
  return e;
}

VideoEncoder::~VideoEncoder() = default;

sim::Result<void> VideoEncoder::drain(bool flushing) {
  Av& av = *av_;
  for (;;) {
    const int r = avcodec_receive_packet(av.codec, av.packet);
    if (r == AVERROR(EAGAIN) || (flushing && r == AVERROR_EOF)) return {};
    if (r < 0) return sim::Error{path_ + ": encoding failed: " + av_message(r)};
    av_packet_rescale_ts(av.packet, av.codec->time_base, av.stream->time_base);
    av.packet->stream_index = av.stream->index;
    const int w = av_interleaved_write_frame(av.format, av.packet);
    if (w < 0) return sim::Error{path_ + ": write error: " + av_message(w)};
  }
}

sim::Result<void> VideoEncoder::add(const Image& image) {
  Av& av = *av_;
  if (finished_) return sim::Error{path_ + ": frame added after the video was finished"};
  if (image.width != av.codec->width || image.height != av.codec->height) {
    return sim::Error{path_ + ": a frame of " + std::to_string(image.width) + " x " + std::to_string(image.height) +
                      " in a video of " + std::to_string(av.codec->width) + " x " + std::to_string(av.codec->height)};
  }
  if (const int r = av_frame_make_writable(av.frame); r < 0) return sim::Error{path_ + ": " + av_message(r)};
  const std::uint8_t* source[1] = {image.rgba.data()};
  const int stride[1] = {image.width * 4};
  sws_scale(av.scale, source, stride, 0, image.height, av.frame->data, av.frame->linesize);
  av.frame->pts = frames_++;
  if (const int r = avcodec_send_frame(av.codec, av.frame); r < 0) {
    return sim::Error{path_ + ": encoding failed: " + av_message(r)};
  }
  return drain(false);
}

sim::Result<void> VideoEncoder::finish() {
  if (finished_) return {};
  finished_ = true;
  Av& av = *av_;
  if (const int r = avcodec_send_frame(av.codec, nullptr); r < 0) {
    return sim::Error{path_ + ": encoding failed: " + av_message(r)};
  }
  if (auto ok = drain(true); !ok) return ok;
  if (const int r = av_write_trailer(av.format); r < 0) {
    return sim::Error{path_ + ": cannot write the MP4 index: " + av_message(r)};
  }
  return {};
}

}  // namespace vertebra::viz
