# Every folder with a CMakeLists.txt under plugins/ is one behaviour plugin.
function(locomod_add_plugin name)
  add_library(locomod_plugin_${name} MODULE ${ARGN})
  target_include_directories(locomod_plugin_${name} PRIVATE ${CMAKE_SOURCE_DIR}/core)
  set_target_properties(locomod_plugin_${name} PROPERTIES
    OUTPUT_NAME ${name} PREFIX "liblocomod_"
    LIBRARY_OUTPUT_DIRECTORY ${LOCOMOD_PLUGIN_DIR}
    C_VISIBILITY_PRESET hidden CXX_VISIBILITY_PRESET hidden)
  add_dependencies(locomod_plugins locomod_plugin_${name})
  set_property(GLOBAL APPEND PROPERTY LOCOMOD_PLUGIN_NAMES ${name})  # the tests discover them here
endfunction()

add_custom_target(locomod_plugins)
file(GLOB children LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(child ${children})
  if(IS_DIRECTORY ${child} AND EXISTS ${child}/CMakeLists.txt)
    add_subdirectory(${child})
  endif()
endforeach()
