# Every folder under plugins/ with a manifest.json is one behaviour, laid out in the build's plugin
# folder by locomod_add_behaviour (the same function out-of-tree behaviours use). Nothing here
# names a behaviour.
include(${CMAKE_SOURCE_DIR}/cmake/locomod_add_behaviour.cmake)
set(LOCOMOD_BEHAVIOUR_OUTPUT_DIR ${LOCOMOD_PLUGIN_DIR})
set(LOCOMOD_PLUGIN_INCLUDE_DIRS ${CMAKE_SOURCE_DIR}/core ${CMAKE_SOURCE_DIR}/plugins/common)
add_custom_target(locomod_plugins)
file(GLOB children LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(child ${children})
  if(NOT EXISTS ${child}/manifest.json)
    continue()
  endif()
  get_filename_component(name ${child} NAME)
  locomod_add_behaviour(${name} ${child})
  if(TARGET locomod_plugin_${name})
    add_dependencies(locomod_plugins locomod_plugin_${name})
  endif()
  set_property(GLOBAL APPEND PROPERTY LOCOMOD_PLUGIN_NAMES ${name})  # the tests discover them here
endforeach()
