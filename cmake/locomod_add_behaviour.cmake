# locomod_add_behaviour(NAME FOLDER): one behaviour folder (docs/plugins.md) laid out under
# ${LOCOMOD_BEHAVIOUR_OUTPUT_DIR}/NAME: every file of FOLDER but its C sources (manifest.json,
# scenes, plans), and lib<NAME>.so built from those sources against nothing but the plugin API.
# The shipped behaviours use it in the tree; behaviours built out of tree get it from
# find_package(locomod), and locomod finds them through LOCOMOD_PLUGIN_PATH.
function(locomod_add_behaviour NAME FOLDER)
  get_filename_component(folder ${FOLDER} ABSOLUTE)
  if(NOT EXISTS ${folder}/manifest.json)
    message(FATAL_ERROR "locomod_add_behaviour(${NAME}): ${folder} has no manifest.json")
  endif()
  if(NOT LOCOMOD_BEHAVIOUR_OUTPUT_DIR)
    set(LOCOMOD_BEHAVIOUR_OUTPUT_DIR ${CMAKE_BINARY_DIR}/behaviours)
  endif()
  set(out ${LOCOMOD_BEHAVIOUR_OUTPUT_DIR}/${NAME})
  file(GLOB_RECURSE files RELATIVE ${folder} CONFIGURE_DEPENDS ${folder}/*)
  foreach(f ${files})
    if(NOT f MATCHES "\\.(c|h)$")
      configure_file(${folder}/${f} ${out}/${f} COPYONLY)
    endif()
  endforeach()
  file(GLOB sources CONFIGURE_DEPENDS ${folder}/*.c)
  if(sources)
    add_library(locomod_plugin_${NAME} MODULE ${sources})
    target_include_directories(locomod_plugin_${NAME} PRIVATE ${LOCOMOD_PLUGIN_INCLUDE_DIRS})
    set_target_properties(locomod_plugin_${NAME} PROPERTIES
      OUTPUT_NAME ${NAME} PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${out} C_VISIBILITY_PRESET hidden)
  endif()
endfunction()
