# firmware/core: the allocation-free logical-neuron runtime and SPI rule learner. Mostly templates over a
# Capacity; the floating-point pieces are compiled once here, without FMA contraction and without errno
# handling, so their results are the same bits on the host and on the Cortex-M4F.
add_library(vertebra_core STATIC
  config_error.cpp
  law_test.cpp
  math.cpp
  stats.cpp
  text_sink.cpp
)
target_include_directories(vertebra_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                           $<INSTALL_INTERFACE:${VERTEBRA_INSTALL_INCLUDEDIR}>)
target_compile_features(vertebra_core PUBLIC cxx_std_20)
target_compile_options(vertebra_core PRIVATE -ffp-contract=off -fno-math-errno)
vertebra_firmware(vertebra_core)
add_library(vertebra::core ALIAS vertebra_core)

