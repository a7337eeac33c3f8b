# Picture tests: the plots (charts, PNG and SVG files, `vertebra plot`), the run-directory reader; the 3-D scene,
# the offscreen renderer, the MP4 encoder and the window viewer when the viewer is built.
add_executable(viz_tests
  chart_test.cpp
  run_data_test.cpp
  cli_plot_test.cpp
)
target_link_libraries(viz_tests PRIVATE vertebra_plot GTest::gtest_main)
target_compile_definitions(viz_tests PRIVATE
  VERTEBRA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  VERTEBRA_CLI="$<TARGET_FILE:vertebra>")
add_dependencies(viz_tests vertebra)
if(TARGET vertebra_viz)
  target_sources(viz_tests PRIVATE render_test.cpp cli_render_test.cpp cli_view_test.cpp)
  target_link_libraries(viz_tests PRIVATE vertebra_viz)
endif()
vertebra_strict(viz_tests)
# One at a time: the window tests each start an X server (xvfb-run -a), and two started together can collide.
gtest_discover_tests(viz_tests TEST_PREFIX "viz." DISCOVERY_TIMEOUT 60 PROPERTIES LABELS viz RESOURCE_LOCK x_display)
