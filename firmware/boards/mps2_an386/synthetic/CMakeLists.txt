# The synthetic 6-module robot and the control loop that drives the learner through it (module image, cycle count).
add_library(vertebra_synthetic_robot STATIC synthetic_robot.cpp control_loop.cpp)
target_include_directories(vertebra_synthetic_robot PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vertebra_synthetic_robot PUBLIC vertebra_core)
vertebra_firmware(vertebra_synthetic_robot)
