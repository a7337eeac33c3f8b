# Install rules of the firmware libraries and the CMake package `Vertebra` (docs/library.md):
#   find_package(Vertebra 0.1 REQUIRED COMPONENTS core protocol hal app)
#   target_link_libraries(my_target PRIVATE Vertebra::core Vertebra::protocol)
# Component = imported target: core (the rule engine), protocol (CAN codecs), hal (the interfaces a board
# implements: header-only), app (the module node: header-only templates over the HAL). Each carries the
# components it needs (app: all three; hal: protocol). Headers go to include/vertebra/ with their repository
# paths, so code that includes "firmware/core/learner.hpp" builds against the tree or the installed package alike.
# The libraries are built for whatever the tree targets: a host tree installs host libraries, a tree configured
# with toolchain/arm-none-eabi-cortex-m4f.cmake Cortex-M4F ones.
include(CMakePackageConfigHelpers)

set(VERTEBRA_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/Vertebra)
set(components core protocol hal app)
foreach(component ${components})
  set_target_properties(vertebra_${component} PROPERTIES EXPORT_NAME ${component})
endforeach()

install(TARGETS vertebra_core vertebra_protocol vertebra_hal vertebra_app
        EXPORT VertebraTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
foreach(dir firmware/core firmware/app protocol hal)
  # hal/host (host implementations) is not part of the package; every other header of these folders is.
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${dir}/ DESTINATION ${VERTEBRA_INSTALL_INCLUDEDIR}/${dir}
          FILES_MATCHING PATTERN "*.hpp" PATTERN host EXCLUDE)
endforeach()
install(FILES ${PROJECT_SOURCE_DIR}/protocol/vertebra.dbc DESTINATION ${CMAKE_INSTALL_DATADIR}/vertebra)

install(EXPORT VertebraTargets NAMESPACE Vertebra:: DESTINATION ${VERTEBRA_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/VertebraConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/VertebraConfig.cmake
                              INSTALL_DESTINATION ${VERTEBRA_CMAKE_DIR})
# 0.x: a minor version may change the interfaces, so only the same minor version is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/VertebraConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/VertebraConfig.cmake ${PROJECT_BINARY_DIR}/VertebraConfigVersion.cmake
        DESTINATION ${VERTEBRA_CMAKE_DIR})
