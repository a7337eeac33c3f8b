# sim_host: the ODE simulator (library vertebra_sim), the `vertebra` command line and the physics benchmark.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)

# The build's version (cmake/version.cmake), regenerated at every build from `git describe`.
set(VERTEBRA_VERSION_CPP ${CMAKE_CURRENT_BINARY_DIR}/version.cpp)
add_custom_target(vertebra_version
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${VERTEBRA_VERSION_CPP}
          -DBASE=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/version.cmake
  BYPRODUCTS ${VERTEBRA_VERSION_CPP}
  COMMENT "version.cpp from git describe")

add_library(vertebra_sim STATIC
  ${VERTEBRA_VERSION_CPP}
  config_error.cpp
  toml_reader.cpp
  robot_config.cpp
  world.cpp
  robot_model.cpp
  body_builder.cpp
  body_plan.cpp
  goal.cpp
  turn_credit.cpp
  progress.cpp
  run_progress.cpp
  recent_track.cpp
  net_speed_watch.cpp
  speed_series.cpp
  run_dir.cpp
  plant.cpp
  gaits.cpp
  gait_runner.cpp
  trajectory.cpp
  recorder.cpp
  sweep.cpp
  reference_speeds.cpp
  body_signature.cpp
)
target_include_directories(vertebra_sim PUBLIC ${PROJECT_SOURCE_DIR})
add_dependencies(vertebra_sim vertebra_version)
target_link_libraries(vertebra_sim PUBLIC vertebra_core PkgConfig::ODE tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
target_compile_definitions(vertebra_sim PRIVATE VERTEBRA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
vertebra_strict(vertebra_sim)

# Command-line pieces in a library so tests can drive the same parser; main.cpp only registers subcommands.
add_library(vertebra_cli STATIC
  cli/run_flags.cpp
  cli/gait_flags.cpp
  cli/cmd_gait.cpp
  cli/cmd_sweep.cpp
  cli/app.cpp
)
target_include_directories(vertebra_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vertebra_cli PUBLIC vertebra_sim CLI11::CLI11)
vertebra_strict(vertebra_cli)

add_executable(vertebra cli/main.cpp)
target_link_libraries(vertebra PRIVATE vertebra_cli)
vertebra_strict(vertebra)

find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(bench_sim_physics bench/bench_physics.cpp)
  target_link_libraries(bench_sim_physics PRIVATE vertebra_sim benchmark::benchmark)
  target_compile_definitions(bench_sim_physics PRIVATE VERTEBRA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  vertebra_strict(bench_sim_physics)
endif()

# The lockstep kit: the plant as a bus node, the module profile from TOML, the run's files and report, and the
# in-process runner of the module firmware (firmware/app) over the host HAL; hil/ builds its SocketCAN runner on it.
add_library(vertebra_lockstep STATIC
  lockstep/profile_config.cpp
  lockstep/learning_log.cpp
  lockstep/learning_progress.cpp
  lockstep/decision_log.cpp
  lockstep/rule_text.cpp
  lockstep/image_files.cpp
  lockstep/learn_runner.cpp
  lockstep/run_faults.cpp
  lockstep/run_report.cpp
  lockstep/credit_probe.cpp
)
target_include_directories(vertebra_lockstep PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vertebra_lockstep PUBLIC vertebra_sim vertebra_app vertebra_hal_host)
vertebra_strict(vertebra_lockstep)
target_sources(vertebra_cli PRIVATE cli/cmd_learn.cpp cli/fault_flags.cpp)
target_link_libraries(vertebra_cli PUBLIC vertebra_lockstep)

# Baseline controllers on the same body (sim_host/baselines, docs/comparison.md): `vertebra baseline`.
add_library(vertebra_baselines STATIC
  baselines/cpg.cpp
  baselines/spsa.cpp
  baselines/es.cpp
  baselines/qlearning.cpp
  baselines/settings.cpp
  baselines/baseline_log.cpp
  baselines/run_spsa.cpp
  baselines/run_es.cpp
  baselines/run_q.cpp
  baselines/runner.cpp
)
target_include_directories(vertebra_baselines PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vertebra_baselines PUBLIC vertebra_lockstep)
vertebra_strict(vertebra_baselines)
target_sources(vertebra_cli PRIVATE cli/cmd_baseline.cpp)
target_link_libraries(vertebra_cli PUBLIC vertebra_baselines)

# Host-in-the-loop over SocketCAN (sim_host/hil, docs/hil.md): `vertebra node`, `vertebra sim`, `vertebra hil`.
add_library(vertebra_hil STATIC
  hil/io_wait.cpp
  hil/line_waker.cpp
  hil/node_runner.cpp
  hil/provisioning_file.cpp
  hil/pty.cpp
  hil/qemu_node.cpp
  hil/sim_runner.cpp
  hil/spawn.cpp
  hil/status_file.cpp
  hil/supervisor.cpp
  hil/sync_listener.cpp
)
target_include_directories(vertebra_hil PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vertebra_hil PUBLIC vertebra_lockstep)
vertebra_strict(vertebra_hil)
target_sources(vertebra_cli PRIVATE cli/learn_report.cpp cli/cmd_node.cpp cli/cmd_sim.cpp cli/cmd_hil.cpp cli/cmd_qemu_node.cpp
                                cli/cmd_credit.cpp)
target_link_libraries(vertebra_cli PUBLIC vertebra_hil)
# The defaults of `vertebra hil --nodes qemu`: the node image of the cortex-m4 build and tools/vcan-run.
target_compile_definitions(vertebra_cli PRIVATE VERTEBRA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Pictures of runs (sim_host/viz, docs/viewer.md): plots always (libpng); the 3-D viewer and the video renderer
# when their libraries are there (viz/CMakeLists.txt, VERTEBRA_VIEWER).
add_subdirectory(viz)
target_sources(vertebra_cli PRIVATE cli/cmd_plot.cpp)
target_link_libraries(vertebra_cli PUBLIC vertebra_plot)
if(VERTEBRA_HAVE_VIEWER)
  target_sources(vertebra_cli PRIVATE cli/view_flags.cpp cli/cmd_render.cpp cli/cmd_view.cpp cli/live_view.cpp)
  target_link_libraries(vertebra_cli PUBLIC vertebra_viz)
else()
  target_sources(vertebra_cli PRIVATE cli/viewer_missing.cpp)
endif()
