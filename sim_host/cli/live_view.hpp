// `vertebra learn --view`: the run goes on a worker thread and reports every control period to a LiveFeed, which
// the viewer's window (on the main thread, where windows must live) shows as it arrives. The feed paces the run
// to the viewer's playback speed while the window is open; closing the window ends the pacing and the view, and
// the run goes on at full speed to its end, writing every file it would have written without --view.
#pragma once

#include <functional>
#include <string>

#include "sim_host/lockstep/learn_runner.hpp"

namespace vertebra::sim::cli {

// False in a build without the viewer (then view, render and learn --view say so, with this reason).
bool viewer_built();
inline constexpr const char* kNoViewer =
    "this vertebra was built without the viewer (configured with VERTEBRA_VIEWER=OFF, or OpenGL, EGL, GLFW, "
    "Dear ImGui or ffmpeg's libraries were missing); run tools/install-deps --viewer, then configure and build again";

// Runs `learn` (which must pass the observer on to run_learn) on a worker thread and shows it in a window titled
// after `out_dir`; returns when both the run and the window are done. An exception thrown by `learn` is rethrown
// here. A window that cannot be opened is reported on stderr and the run goes on without it.
// `frames` > 0 closes the window after that many frames, saving the last as the PNG `screenshot` unless it is ""
// (scripted runs, tests).
void learn_with_view(const std::string& out_dir, const std::function<void(lockstep::RunObserver*)>& learn,
                     long frames = 0, const std::string& screenshot = "");

}  // namespace vertebra::sim::cli
