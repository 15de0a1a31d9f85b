# FtbPlugin.cmake — ftb_add_plugin(), the one definition of how an FTB plugin library is built.
#
# Shipped with the SDK (installed next to ftbConfig.cmake, which includes it) and used by the
# FTB build itself for its shipped plugins (plugins/CMakeLists.txt wraps it) and the template.
# Needs the target ftb::plugin_api: find_package(ftb) provides it, the FTB build defines it.
#
#   ftb_add_plugin(<target> [OUTPUT_DIRECTORY <dir>] [INSTALL_DESTINATION <dir>] <source>...)
#
# makes <target>.so: a MODULE library (loaded by path with dlopen, never linked against) without
# the "lib" prefix, compiled as C99 (no extensions) against ftb::plugin_api with hidden symbol
# visibility, so that ftb_plugin_entry (FTB_PLUGIN_EXPORT) is its only export, linked with the
# C math library and with undefined symbols as a link error (a plugin cannot silently depend on
# symbols of the host: that would be a dlopen failure at the user's). OUTPUT_DIRECTORY puts the
# .so there instead of the current binary folder; INSTALL_DESTINATION adds an install rule, e.g.
# `INSTALL_DESTINATION ${FTB_PLUGIN_DIR}` for the installed FTB's plugin folder.
#
# ftb_plugin_library() is the same function under a second name: the FTB build shadows
# ftb_add_plugin() with a wrapper for its shipped plugins and calls this one from it.
include_guard(GLOBAL)

function(ftb_plugin_library target)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "OUTPUT_DIRECTORY;INSTALL_DESTINATION" "")
  if(NOT arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "ftb_add_plugin(${target}): no source files given")
  endif()
  if(NOT TARGET ftb::plugin_api)
    message(FATAL_ERROR "ftb_add_plugin(${target}): target ftb::plugin_api missing; "
                        "call find_package(ftb) first")
  endif()
  add_library(${target} MODULE ${arg_UNPARSED_ARGUMENTS})
  target_link_libraries(${target} PRIVATE ftb::plugin_api)
  if(UNIX AND NOT APPLE)
    target_link_libraries(${target} PRIVATE m)  # exp, sin ... live in libm on Linux
    target_link_options(${target} PRIVATE -Wl,--no-undefined)
  elseif(APPLE)
    target_link_options(${target} PRIVATE -Wl,-undefined,error)
  endif()
  set_target_properties(${target} PROPERTIES
    PREFIX ""
    C_STANDARD 99
    C_STANDARD_REQUIRED ON
    C_EXTENSIONS OFF
    C_VISIBILITY_PRESET hidden
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  if(arg_OUTPUT_DIRECTORY)
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${arg_OUTPUT_DIRECTORY})
  endif()
  if(arg_INSTALL_DESTINATION)
    install(TARGETS ${target} LIBRARY DESTINATION ${arg_INSTALL_DESTINATION})
  endif()
endfunction()

function(ftb_add_plugin target)
  ftb_plugin_library(${target} ${ARGN})
endfunction()
