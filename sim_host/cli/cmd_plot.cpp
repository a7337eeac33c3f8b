// vertebra plot: a run's learning curves and its centre of mass's path as PNG and SVG, or a benchmark's figure
// from tools/bench-learning's bench.json, tools/bench-compare's compare.json or tools/bench-scaling's
// scaling.json (sim_host/viz/run_plots.hpp, compare_figure.hpp, scaling_plot.hpp, docs/viewer.md).
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "sim_host/cli/app.hpp"
#include "sim_host/viz/chart.hpp"
#include "sim_host/viz/compare_figure.hpp"
#include "sim_host/viz/run_plots.hpp"
#include "sim_host/viz/scaling_plot.hpp"

namespace vertebra::sim::cli {
namespace {

struct PlotCommand {
  std::string run_dir;
  std::string bench;
  std::string compare;
  std::string scaling;
  std::string out;
  int width = 900;
};

void save(const viz::Figure& figure, const std::string& stem) {
  if (auto ok = viz::save_figure(figure, stem); !ok) throw CommandError(ok.error().message);
  std::printf("wrote %s.png, %s.svg\n", stem.c_str(), stem.c_str());
}

std::string out_dir(const std::string& flag, const std::string& fallback) {
  const std::string dir = flag.empty() ? fallback : flag;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw CommandError("--out " + dir + ": cannot create the directory: " + ec.message());
  return dir;
}

void run_plot_command(const PlotCommand& cmd) {
  const int given = static_cast<int>(!cmd.run_dir.empty()) + static_cast<int>(!cmd.bench.empty()) +
                    static_cast<int>(!cmd.compare.empty()) + static_cast<int>(!cmd.scaling.empty());
  if (given != 1) throw CommandError("give a RUN_DIR, --bench FILE, --compare FILE or --scaling FILE (one of them)");
  if (!cmd.compare.empty()) {
    auto figure = viz::compare_figure(cmd.compare, cmd.width);
    if (!figure) throw CommandError(figure.error().message);
    const std::string parent = std::filesystem::path(cmd.compare).parent_path().string();
    const std::string dir = out_dir(cmd.out, parent.empty() ? "." : parent);
    save(*figure, (std::filesystem::path(dir) / "compare").string());
    return;
  }
  if (!cmd.scaling.empty()) {
    auto figure = viz::scaling_figure(cmd.scaling, cmd.width);
    if (!figure) throw CommandError(figure.error().message);
    const std::string parent = std::filesystem::path(cmd.scaling).parent_path().string();
    const std::string dir = out_dir(cmd.out, parent.empty() ? "." : parent);
    save(*figure, (std::filesystem::path(dir) / "scaling").string());
    return;
  }
  if (!cmd.bench.empty()) {
    auto figure = viz::bench_figure(cmd.bench, cmd.width);
    if (!figure) throw CommandError(figure.error().message);
    const std::string parent = std::filesystem::path(cmd.bench).parent_path().string();
    const std::string dir = out_dir(cmd.out, parent.empty() ? "." : parent);
    save(*figure, (std::filesystem::path(dir) / "bench").string());
    return;
  }
  auto run = viz::load_run(cmd.run_dir, {.trajectory = false, .log = true});
  if (!run) throw CommandError(run.error().message);
  if (run->log.rows.empty()) throw CommandError(cmd.run_dir + "/log.csv: no rows to plot");
  const std::string dir = out_dir(cmd.out, (std::filesystem::path(cmd.run_dir) / "plots").string());
  save(viz::learning_curves_figure(*run, cmd.width), (std::filesystem::path(dir) / "learning_curves").string());
  save(viz::path_figure(*run, std::min(cmd.width, 700)), (std::filesystem::path(dir) / "path").string());
}

}  // namespace

void add_plot_command(CLI::App& app) {
  auto state = std::make_shared<PlotCommand>();
  CLI::App* cmd = app.add_subcommand(
      "plot", "Plot a run (learning curves, the centre of mass's path) or a benchmark as PNG and SVG");
  cmd->add_option("RUN_DIR", state->run_dir, "A run's output directory (log.csv, learning.csv, summary.json)");
  cmd->add_option("--bench", state->bench, "tools/bench-learning's bench.json instead of a run")->type_name("FILE");
  cmd->add_option("--compare", state->compare, "tools/bench-compare's compare.json instead of a run")->type_name("FILE");
  cmd->add_option("--scaling", state->scaling, "tools/bench-scaling's scaling.json instead of a run")->type_name("FILE");
  cmd->add_option("--out", state->out,
                  "Output directory (default: RUN_DIR/plots, or the directory of bench.json, compare.json or scaling.json)")
      ->type_name("DIR");
  cmd->add_option("--width", state->width, "Figure width in pixels")->check(CLI::Range(320, 4000))->capture_default_str();
  cmd->callback([state] { run_plot_command(*state); });
}

}  // namespace vertebra::sim::cli
