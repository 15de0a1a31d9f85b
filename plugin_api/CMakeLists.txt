# The plugin ABI: one C header, no library. Plugins link ftb::plugin_api and nothing else.
add_library(ftb_plugin_api INTERFACE)
add_library(ftb::plugin_api ALIAS ftb_plugin_api)
set_target_properties(ftb_plugin_api PROPERTIES EXPORT_NAME plugin_api)
set(FTB_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/ftb)
target_include_directories(ftb_plugin_api INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${FTB_INSTALL_INCLUDEDIR}>)
install(FILES ftb_plugin.h DESTINATION ${FTB_INSTALL_INCLUDEDIR})

# ftb_add_plugin() (cmake/FtbPlugin.cmake): the FTB build uses the same file as the SDK.
include(cmake/FtbPlugin.cmake)

# The SDK: the CMake package `ftb` in <prefix>/lib/cmake/ftb (see cmake/ftbConfig.cmake.in):
# the exported target ftb::plugin_api, ftb_add_plugin(), FTB_PLUGIN_DIR, FTB_EXECUTABLE and
# the ABI version, read from the header so that there is one source of truth.
file(STRINGS ftb_plugin.h abi_lines REGEX "^#define FTB_ABI_VERSION_(MAJOR|MINOR|PATCH) ")
foreach(part MAJOR MINOR PATCH)
  if(NOT abi_lines MATCHES "FTB_ABI_VERSION_${part} +([0-9]+)")
    message(FATAL_ERROR "ftb_plugin.h: FTB_ABI_VERSION_${part} not found")
  endif()
  set(FTB_ABI_VERSION_${part} ${CMAKE_MATCH_1})
endforeach()
set(FTB_ABI_VERSION ${FTB_ABI_VERSION_MAJOR}.${FTB_ABI_VERSION_MINOR}.${FTB_ABI_VERSION_PATCH})

include(CMakePackageConfigHelpers)
set(FTB_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/ftb)
install(TARGETS ftb_plugin_api EXPORT ftbTargets)
install(EXPORT ftbTargets NAMESPACE ftb:: DESTINATION ${FTB_INSTALL_CMAKEDIR})
configure_package_config_file(cmake/ftbConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/ftbConfig.cmake
  INSTALL_DESTINATION ${FTB_INSTALL_CMAKEDIR}
  PATH_VARS FTB_INSTALL_INCLUDEDIR CMAKE_INSTALL_BINDIR FTB_PLUGIN_SUBDIR)
# FTB's release version; SameMajorVersion (the ABI major is what the host checks: see the
# config file's header for the reasoning).
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/ftbConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/ftbConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/ftbConfigVersion.cmake cmake/FtbPlugin.cmake
        DESTINATION ${FTB_INSTALL_CMAKEDIR})
