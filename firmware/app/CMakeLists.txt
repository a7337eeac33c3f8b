# The module node: header-only templates over the HAL types (a board or a host runner instantiates them).
add_library(vertebra_app INTERFACE)
add_library(vertebra::app ALIAS vertebra_app)
target_include_directories(vertebra_app INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                           $<INSTALL_INTERFACE:${VERTEBRA_INSTALL_INCLUDEDIR}>)
target_link_libraries(vertebra_app INTERFACE vertebra_core vertebra_protocol vertebra_hal)
