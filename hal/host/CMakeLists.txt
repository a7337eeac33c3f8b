# vertebra_hal_host: host implementations of the HAL interfaces: the in-process CAN bus, the simulated joint
# (SENSOR/MOTOR frames), clocks, file and memory storage.
add_library(vertebra_hal_host STATIC
  in_process_bus.cpp
  memory_storage.cpp
  file_storage.cpp)
add_library(vertebra::hal_host ALIAS vertebra_hal_host)
target_include_directories(vertebra_hal_host PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(vertebra_hal_host PUBLIC vertebra_hal vertebra_protocol)
vertebra_strict(vertebra_hal_host)
# The headers are also compiled into firmware-style code (the node template over InProcessPort): keep them
# free of conversion warnings too.
target_compile_options(vertebra_hal_host PRIVATE -Wconversion -Wsign-conversion)

# ---- SocketCAN port (hal/host/socketcan*, owned by the SocketCAN port's author) -------------------------------
# Add the SocketCAN sources, tests' needs and link options here; they become part of vertebra_hal_host.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/socketcan_port.cpp)
  target_sources(vertebra_hal_host PRIVATE socketcan_port.cpp)
endif()
# ---- end of SocketCAN section ---------------------------------------------------------------------------------
