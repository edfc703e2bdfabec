# The include check of the rooms and layers (cmake/check_room_includes.cmake), in script mode:
# no build needed.
get_property(checks GLOBAL PROPERTY LOCOMOD_INCLUDE_CHECKS)
foreach(check ${checks})
  string(REPLACE "|" ";" fields "${check}")
  list(GET fields 0 name)
  list(GET fields 1 dir)
  list(GET fields 2 allowed)
  # The real tree passes, exactly as the build runs the check.
  add_test(NAME include_check_passes_${name}
           COMMAND ${CMAKE_COMMAND} -DNAME=${name} -DDIR=${dir} -DALLOWED=${allowed} -DROOT=${CMAKE_SOURCE_DIR}
                   -P ${LOCOMOD_CHECK_INCLUDES})
  if(name STREQUAL "evaluation")
    set(evaluation_allowed "${allowed}")
  endif()
endforeach()

# Copies of real files with forbidden includes added fail, naming file, line and room.
add_test(NAME include_check_refuses_undeclared_rooms
         COMMAND ${CMAKE_COMMAND} -DCHECK=${LOCOMOD_CHECK_INCLUDES} -DSOURCE=${CMAKE_SOURCE_DIR}
                 -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/include-check-scratch -DALLOWED=${evaluation_allowed}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/include_check_refuses.cmake)

# The function length check refuses a function of 61 lines, naming file, line and length.
add_test(NAME function_length_check_refuses_long_functions
         COMMAND python3 ${CMAKE_SOURCE_DIR}/scripts/check_function_length.py
                 --root ${CMAKE_CURRENT_SOURCE_DIR}/function_length_fixture)
set_tests_properties(function_length_check_refuses_long_functions PROPERTIES
                     PASS_REGULAR_EXPRESSION "too long: core/long_function.cpp:2: long_function is 61 lines")
