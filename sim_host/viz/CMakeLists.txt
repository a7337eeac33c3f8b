# sim_host/viz: pictures of runs.
#   vertebra_plot  run files, charts, SVG and PNG (cairo; always built)
#   vertebra_viz   the 3-D scene, its OpenGL drawing, the offscreen (EGL) and window (GLFW + Dear ImGui)
#                  surfaces, the MP4 encoder (libavcodec): `vertebra view`, `vertebra render`, `learn --view`.
#                  One scene description and one renderer: only the surface differs between view and render.
# VERTEBRA_VIEWER: AUTO (default) builds vertebra_viz when its libraries are found and says what is missing
# otherwise; ON requires them (tools/test sets it); OFF never builds it.
set(VERTEBRA_VIEWER AUTO CACHE STRING "Build the 3-D viewer and renderer: AUTO, ON or OFF")
set_property(CACHE VERTEBRA_VIEWER PROPERTY STRINGS AUTO ON OFF)

pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-svg cairo-png)
add_library(vertebra_plot STATIC
  image.cpp
  cairo_image.cpp
  png_file.cpp
  canvas.cpp
  image_text.cpp
  chart.cpp
  run_data.cpp
  run_plots.cpp
  scaling_plot.cpp
  compare_figure.cpp
)
target_include_directories(vertebra_plot PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vertebra_plot PUBLIC vertebra_sim PRIVATE PkgConfig::CAIRO)
vertebra_strict(vertebra_plot)

set(VERTEBRA_HAVE_VIEWER OFF PARENT_SCOPE)
set(VERTEBRA_HAVE_VIEWER OFF)
if(NOT VERTEBRA_VIEWER STREQUAL "OFF")
  find_package(OpenGL COMPONENTS OpenGL EGL)
  pkg_check_modules(VIEWER_LIBS IMPORTED_TARGET glfw3 libavcodec libavformat libavutil libswscale)
  find_path(GLM_INCLUDE_DIR glm/glm.hpp)
  pkg_check_modules(IMGUI IMPORTED_TARGET imgui)  # Debian's imgui.pc also links stb, which ImGui's fonts use
  set(missing "")
  if(NOT OpenGL_OpenGL_FOUND OR NOT OpenGL_EGL_FOUND)
    list(APPEND missing "OpenGL/EGL (libgl-dev libegl-dev)")
  endif()
  if(NOT VIEWER_LIBS_FOUND)
    list(APPEND missing "GLFW or ffmpeg's libraries (libglfw3-dev libavcodec-dev libavformat-dev libswscale-dev)")
  endif()
  if(NOT GLM_INCLUDE_DIR)
    list(APPEND missing "GLM (libglm-dev)")
  endif()
  if(NOT IMGUI_FOUND)
    list(APPEND missing "Dear ImGui (libimgui-dev)")
  endif()
  if(missing)
    string(JOIN "; " what ${missing})
    if(VERTEBRA_VIEWER STREQUAL "ON")
      message(FATAL_ERROR "VERTEBRA_VIEWER=ON but missing: ${what}. Run tools/install-deps --viewer.")
    endif()
    message(STATUS "Viewer and renderer NOT built (vertebra view/render/learn --view will say so): missing ${what}. "
                   "tools/install-deps --viewer installs them.")
  else()
    set(VERTEBRA_HAVE_VIEWER ON PARENT_SCOPE)
    set(VERTEBRA_HAVE_VIEWER ON)
    message(STATUS "Viewer and renderer: built")
  endif()
endif()

if(VERTEBRA_HAVE_VIEWER)
  add_library(vertebra_viz STATIC
    scene.cpp
    camera.cpp
    gl_renderer.cpp
    offscreen_surface.cpp
    video_encoder.cpp
    progress_bar.cpp
    frame_renderer.cpp
    window_surface.cpp
    viewer_panel.cpp
    viewer.cpp
  )
  target_include_directories(vertebra_viz PUBLIC ${PROJECT_SOURCE_DIR})
  target_include_directories(vertebra_viz SYSTEM PUBLIC ${GLM_INCLUDE_DIR})
  target_link_libraries(vertebra_viz PUBLIC vertebra_plot PRIVATE OpenGL::OpenGL OpenGL::EGL PkgConfig::VIEWER_LIBS
                        PkgConfig::IMGUI)
  target_compile_definitions(vertebra_viz PRIVATE GL_GLEXT_PROTOTYPES GLFW_INCLUDE_NONE)
  vertebra_strict(vertebra_viz)
endif()
