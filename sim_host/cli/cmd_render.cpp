// vertebra render: pictures of a run without a window (sim_host/viz/frame_renderer.hpp, docs/viewer.md): an
// H.264 MP4 of trajectory.bin, or with --strip N a PNG of N pictures side by side.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "sim_host/cli/app.hpp"
#include "sim_host/cli/view_flags.hpp"
#include "sim_host/viz/frame_renderer.hpp"
#include "sim_host/viz/run_data.hpp"

namespace vertebra::sim::cli {
namespace {

struct RenderCommand {
  std::string run_dir;
  std::string out;
  int fps = 30;
  std::string size;
  std::optional<double> from, to;
  std::string camera = "follow";
  int strip = 0;
  bool quiet = false;
};

bool ends_with(const std::string& text, const std::string& end) {
  return text.size() >= end.size() && text.compare(text.size() - end.size(), end.size(), end) == 0;
}

void run_render_command(const RenderCommand& cmd) {
  const bool strip = cmd.strip > 0;
  if (strip && !ends_with(cmd.out, ".png")) throw CommandError("--out " + cmd.out + ": a --strip is a PNG (name it .png)");
  if (!strip && !ends_with(cmd.out, ".mp4")) throw CommandError("--out " + cmd.out + ": a video is an MP4 (name it .mp4)");
  if (cmd.from && cmd.to && *cmd.to <= *cmd.from) throw CommandError("--to must be after --from");
  const PictureSize size = parse_picture_size(cmd.size.empty() ? (strip ? "320x240" : "960x540") : cmd.size, "--size");
  if (!strip && (size.width % 2 != 0 || size.height % 2 != 0)) {
    throw CommandError("--size " + cmd.size + ": H.264 needs an even width and height");
  }
  viz::RenderOptions options;
  options.width = size.width;
  options.height = size.height;
  options.fps = cmd.fps;
  options.from = cmd.from;
  options.to = cmd.to;
  options.camera = parse_camera_flag(cmd.camera, "--camera", false);
  options.progress = !cmd.quiet;

  auto run = viz::load_run(cmd.run_dir, {.trajectory = true, .log = false});
  if (!run) throw CommandError(run.error().message);
  const viz::SceneSource source(std::move(run.value()));
  const std::filesystem::path parent = std::filesystem::path(cmd.out).parent_path();
  std::error_code ec;
  if (!parent.empty()) std::filesystem::create_directories(parent, ec);
  if (ec) throw CommandError("--out " + cmd.out + ": cannot create " + parent.string() + ": " + ec.message());
  if (strip) {
    if (auto ok = viz::render_strip(source, options, cmd.strip, cmd.out); !ok) throw CommandError(ok.error().message);
    std::printf("wrote %s (%d picture%s)\n", cmd.out.c_str(), cmd.strip, cmd.strip == 1 ? "" : "s");
    return;
  }
  auto frames = viz::render_video(source, options, cmd.out);
  if (!frames) throw CommandError(frames.error().message);
  std::printf("wrote %s (%ld frames, %.2f s at %d fps)\n", cmd.out.c_str(), *frames,
              static_cast<double>(*frames) / cmd.fps, cmd.fps);
}

}  // namespace

void add_render_command(CLI::App& app) {
  auto state = std::make_shared<RenderCommand>();
  CLI::App* cmd = app.add_subcommand(
      "render", "Render a run's trajectory.bin offscreen (no display needed) to an MP4, or a strip of pictures to a PNG");
  cmd->add_option("RUN_DIR", state->run_dir, "A run's output directory (trajectory.bin; summary.json for the goal)")
      ->required();
  cmd->add_option("--out", state->out, "The MP4 to write (with --strip: the PNG)")->required()->type_name("FILE");
  cmd->add_option("--fps", state->fps, "Frames per second of the video")->check(CLI::Range(1, 240))->capture_default_str();
  cmd->add_option("--size", state->size, "Picture size, WIDTHxHEIGHT (default 960x540; with --strip 320x240 each)")
      ->type_name("WxH");
  cmd->add_option("--from", state->from, "Start at this simulated time (s; default: the first frame)")
      ->check(CLI::NonNegativeNumber)
      ->type_name("S");
  cmd->add_option("--to", state->to, "End at this simulated time (s; default: the last frame)")
      ->check(CLI::NonNegativeNumber)
      ->type_name("S");
  cmd->add_option("--camera", state->camera, "follow (behind and above), top (straight down) or side")
      ->type_name("follow|top|side")
      ->capture_default_str();
  cmd->add_option("--strip", state->strip, "Write N pictures spread over [from, to] side by side to a PNG instead")
      ->check(CLI::Range(1, 64))
      ->type_name("N");
  cmd->add_flag("--quiet", state->quiet, "No progress bar");
  cmd->callback([state] { run_render_command(*state); });
}

}  // namespace vertebra::sim::cli
