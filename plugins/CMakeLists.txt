# Every folder under plugins/ with a manifest.json is one behaviour. It lands in the build's
# plugin folder as <name>/manifest.json and, when the folder holds C sources, <name>/lib<name>.so
# built from them against nothing but core/plugin_api.h. Nothing here names a behaviour.
add_custom_target(locomod_plugins)
file(GLOB children LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(child ${children})
  if(NOT EXISTS ${child}/manifest.json)
    continue()
  endif()
  get_filename_component(name ${child} NAME)
  configure_file(${child}/manifest.json ${LOCOMOD_PLUGIN_DIR}/${name}/manifest.json COPYONLY)
  file(GLOB sources CONFIGURE_DEPENDS ${child}/*.c)
  if(sources)
    add_library(locomod_plugin_${name} MODULE ${sources})
    target_include_directories(locomod_plugin_${name} PRIVATE ${CMAKE_SOURCE_DIR}/core)
    set_target_properties(locomod_plugin_${name} PROPERTIES
      OUTPUT_NAME ${name} PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${LOCOMOD_PLUGIN_DIR}/${name}
      C_VISIBILITY_PRESET hidden)
    add_dependencies(locomod_plugins locomod_plugin_${name})
  endif()
  set_property(GLOBAL APPEND PROPERTY LOCOMOD_PLUGIN_NAMES ${name})  # the tests discover them here
endforeach()
