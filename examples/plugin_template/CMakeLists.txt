# The FTB plugin template — builds against an installed FTB, against an FTB source tree, or as
# part of the FTB build. Against an installed FTB (the CMake package `ftb`, see README.md) a
# plugin's CMakeLists.txt needs only
#
#   find_package(ftb 0.1 REQUIRED)
#   ftb_add_plugin(dahl_friction dahl_friction.c)
#
#   cmake -S examples/plugin_template -B /tmp/dahl -DCMAKE_PREFIX_PATH=<ftb install prefix>
#   cmake --build /tmp/dahl
#
# Without an installed FTB, against its source tree: -DFTB_PLUGIN_API_DIR=<ftb source>/plugin_api.
# The result is dahl_friction.so; point `ftb --plugins` at its folder.
cmake_minimum_required(VERSION 3.18)
project(ftb_plugin_template VERSION 1.0.0 LANGUAGES C)

if(TARGET ftb::plugin_api)
  # Inside the FTB build: the tests' plugin folder, not the shipped one, and not installed
  # (ftb_add_plugin is the shipped plugins' wrapper there; ftb_plugin_library the SDK's own).
  ftb_plugin_library(dahl_friction dahl_friction.c
                     OUTPUT_DIRECTORY ${FTB_PLUGIN_TEMPLATE_OUTPUT_DIR})
  target_link_libraries(dahl_friction PRIVATE ftb::warnings)
  return()
endif()

find_package(ftb 0.1 CONFIG QUIET)
if(NOT ftb_FOUND)
  set(FTB_PLUGIN_API_DIR "" CACHE PATH "Folder holding ftb_plugin.h (<ftb source>/plugin_api)")
  if(NOT EXISTS "${FTB_PLUGIN_API_DIR}/ftb_plugin.h")
    message(FATAL_ERROR "FTB not found: install FTB and pass -DCMAKE_PREFIX_PATH=<its prefix> "
                        "(find_package(ftb)), or pass -DFTB_PLUGIN_API_DIR=<ftb source>/plugin_api")
  endif()
  add_library(ftb_plugin_api_template INTERFACE)
  add_library(ftb::plugin_api ALIAS ftb_plugin_api_template)
  target_include_directories(ftb_plugin_api_template INTERFACE "${FTB_PLUGIN_API_DIR}")
  include("${FTB_PLUGIN_API_DIR}/cmake/FtbPlugin.cmake")  # ftb_add_plugin, as the package has it
endif()

# dahl_friction.so: a MODULE library (loaded with dlopen), C99, hidden visibility, no undefined
# symbols (plugin_api/cmake/FtbPlugin.cmake says why).
ftb_add_plugin(dahl_friction dahl_friction.c)
target_compile_options(dahl_friction PRIVATE -Wall -Wextra -Wpedantic)
