# Checks the project includes of one room or layer against what it may include.
#
#   cmake -DNAME=<room or layer> -DDIR=<its folder> -DALLOWED=<a,b,...> [-DROOT=<tree>]
#         [-DSTAMP=<file>] -P check_room_includes.cmake
#
# Every #include of a .c/.cc/.cpp/.h/.hpp file under DIR is classified by what it names: a
# path under core/, sim/ or plugins/ is that layer; server/<room>/... is that room; anything
# else (the standard library, Eigen, plugin_api.h through an include folder) is not checked.
# A quoted include that exists relative to the including file ("../common/plugin_kit.h") is
# classified by where it really is, so that relative paths cannot reach around the check.
# NAME itself is always allowed. A file directly in server/ is in no room and always refused.
# Exits nonzero listing every "file:line" with the include and the room it reaches; on
# success touches STAMP (the build's record that the check passed).
cmake_minimum_required(VERSION 3.16)

foreach(var NAME DIR ALLOWED)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "check_room_includes: -D${var}=... is required")
  endif()
endforeach()
if(NOT DEFINED ROOT)
  get_filename_component(ROOT "${CMAKE_CURRENT_LIST_DIR}/.." ABSOLUTE)
endif()
get_filename_component(ROOT "${ROOT}" ABSOLUTE)
string(REPLACE "," ";" allowed "${ALLOWED}")
list(APPEND allowed ${NAME})

# The layer or room a path relative to ROOT belongs to; "" when it is none of the project's.
function(classify rel out)
  set(result "")
  if(rel MATCHES "^(core|sim|plugins)/")
    set(result "${CMAKE_MATCH_1}")
  elseif(rel MATCHES "^server/([^/]+)/")
    set(result "${CMAKE_MATCH_1}")
  elseif(rel MATCHES "^server/[^/]+$")
    set(result "<no room>")
  endif()
  set(${out} "${result}" PARENT_SCOPE)
endfunction()

file(GLOB_RECURSE files LIST_DIRECTORIES false
     "${DIR}/*.c" "${DIR}/*.cc" "${DIR}/*.cpp" "${DIR}/*.h" "${DIR}/*.hpp")
list(SORT files)
set(problems "")
foreach(file ${files})
  get_filename_component(folder "${file}" DIRECTORY)
  file(STRINGS "${file}" lines)
  set(line_no 0)
  foreach(line IN LISTS lines)
    math(EXPR line_no "${line_no} + 1")
    if(NOT line MATCHES "^[ \t]*#[ \t]*include[ \t]*([\"<])([^\">]+)[\">]")
      continue()
    endif()
    set(quote "${CMAKE_MATCH_1}")
    set(included "${CMAKE_MATCH_2}")
    set(rel "${included}")
    if(quote STREQUAL "\"" AND EXISTS "${folder}/${included}")
      get_filename_component(resolved "${folder}/${included}" ABSOLUTE)
      file(RELATIVE_PATH rel "${ROOT}" "${resolved}")
    endif()
    classify("${rel}" target)
    if(target STREQUAL "")
      continue()
    endif()
    list(FIND allowed "${target}" found)
    if(found EQUAL -1)
      file(RELATIVE_PATH shown "${ROOT}" "${file}")
      if(target STREQUAL "<no room>")
        set(why "a file directly in server/ is in no room (server/<room>/...)")
      else()
        string(REPLACE ";" " " may "${allowed}")
        set(why "'${target}' is not a dependency of '${NAME}' (which may include: ${may})")
      endif()
      if(quote STREQUAL "<")
        set(written "<${included}>")
      else()
        set(written "\"${included}\"")
      endif()
      string(APPEND problems "\n  ${shown}:${line_no}: #include ${written}: ${why}")
    endif()
  endforeach()
endforeach()

if(NOT problems STREQUAL "")
  message(FATAL_ERROR "forbidden include in '${NAME}':${problems}\n"
                      "Declare the dependency (locomod_room DEPENDS) or move the shared piece down.")
endif()
if(DEFINED STAMP)
  file(WRITE "${STAMP}" "")  # creates the folder too
endif()
