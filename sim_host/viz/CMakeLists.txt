# sim_host/viz: pictures of runs.
#   vertebra_plot  run files, charts, SVG and PNG (cairo; always built)
#   vertebra_viz   the 3-D scene, its OpenGL drawing, the offscreen (EGL) and window (GLFW + Dear ImGui)
#                  surfaces, the MP4 encoder (libavcodec): `vertebra view`, `vertebra render`, `learn --view`.
# VERTEBRA_VIEWER: AUTO (default) builds vertebra_viz when its libraries are found and says what is missing
# otherwise; ON requires them (tools/test); OFF never builds it.
set(VERTEBRA_VIEWER AUTO CACHE STRING "Build the 3-D viewer and renderer: AUTO, ON or OFF")
set_property(CACHE VERTEBRA_VIEWER PROPERTY STRINGS AUTO ON OFF)

pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-svg cairo-png)
add_library(vertebra_plot STATIC
  image.cpp
  png_file.cpp
  canvas.cpp
  chart.cpp
  run_data.cpp
  run_plots.cpp
)
target_include_directories(vertebra_plot PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vertebra_plot PUBLIC vertebra_sim PRIVATE PkgConfig::CAIRO)
vertebra_strict(vertebra_plot)

# The 3-D viewer and renderer are not built yet: scene.cpp, camera.cpp and gl_renderer.cpp are drafts.
set(VERTEBRA_HAVE_VIEWER OFF PARENT_SCOPE)
