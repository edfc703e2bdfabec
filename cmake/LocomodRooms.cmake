# Rooms: server/<room>/ is one static library that may include only itself and the rooms and
# layers it names. The build checks that before compiling (cmake/check_room_includes.cmake).

set(LOCOMOD_CHECK_INCLUDES ${CMAKE_CURRENT_LIST_DIR}/check_room_includes.cmake)

# locomod_check_includes(NAME <name> DIR <folder> ALLOWED <rooms and layers...> TARGETS <targets...>)
# Fails the build of TARGETS when a file under DIR includes a room or layer (core, sim, plugins,
# server/<room>) that is neither NAME nor in ALLOWED. The check runs again whenever a file under
# DIR changes; the tests (tests/build) read the checks back from LOCOMOD_INCLUDE_CHECKS.
function(locomod_check_includes)
  cmake_parse_arguments(arg "" "NAME;DIR" "ALLOWED;TARGETS" ${ARGN})
  file(GLOB_RECURSE files CONFIGURE_DEPENDS LIST_DIRECTORIES false
       ${arg_DIR}/*.c ${arg_DIR}/*.cc ${arg_DIR}/*.cpp ${arg_DIR}/*.h ${arg_DIR}/*.hpp)
  string(REPLACE ";" "," allowed "${arg_ALLOWED}")
  set(stamp ${CMAKE_BINARY_DIR}/include-checks/${arg_NAME}.stamp)
  add_custom_command(OUTPUT ${stamp}
    COMMAND ${CMAKE_COMMAND} -DNAME=${arg_NAME} -DDIR=${arg_DIR} -DALLOWED=${allowed}
            -DROOT=${CMAKE_SOURCE_DIR} -DSTAMP=${stamp} -P ${LOCOMOD_CHECK_INCLUDES}
    DEPENDS ${files} ${LOCOMOD_CHECK_INCLUDES}
    COMMENT "Checking the includes of ${arg_NAME}"
    VERBATIM)
  add_custom_target(locomod_${arg_NAME}_includes DEPENDS ${stamp})
  foreach(target ${arg_TARGETS})
    add_dependencies(${target} locomod_${arg_NAME}_includes)
  endforeach()
  set_property(GLOBAL APPEND PROPERTY LOCOMOD_INCLUDE_CHECKS "${arg_NAME}|${arg_DIR}|${allowed}")
endfunction()

# locomod_room(NAME <room> DEPENDS <rooms and layers...> [LIBS <external libraries...>])
# Builds server/<room>/*.cpp as locomod_<room>, linked to the rooms and layers it depends on
# (public: its headers include theirs) and to LIBS (private: no room header exposes them).
function(locomod_room)
  cmake_parse_arguments(arg "" "NAME" "DEPENDS;LIBS" ${ARGN})
  set(dir ${CMAKE_CURRENT_SOURCE_DIR}/${arg_NAME})
  file(GLOB sources CONFIGURE_DEPENDS ${dir}/*.cpp)
  add_library(locomod_${arg_NAME} STATIC ${sources})
  set(deps)
  foreach(dep ${arg_DEPENDS})
    list(APPEND deps locomod_${dep})
  endforeach()
  target_link_libraries(locomod_${arg_NAME} PUBLIC ${deps} PRIVATE ${arg_LIBS})
  locomod_check_includes(NAME ${arg_NAME} DIR ${dir} ALLOWED ${arg_DEPENDS} TARGETS locomod_${arg_NAME})
endfunction()
