# vertebra_protocol: the CAN message set (identifiers, payload codecs with range checks, bus-load arithmetic)
# and the SLCAN line codec (CAN frames as ASCII lines on a UART).
# Freestanding: builds for the host and for the Cortex-M4F module firmware alike.
add_library(vertebra_protocol STATIC
  codec_cycle.cpp
  codec_status.cpp
  codec_service.cpp
  rule_record.cpp
  slcan.cpp)
add_library(vertebra::protocol ALIAS vertebra_protocol)
target_include_directories(vertebra_protocol PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                           $<INSTALL_INTERFACE:${VERTEBRA_INSTALL_INCLUDEDIR}>)
vertebra_firmware(vertebra_protocol)
