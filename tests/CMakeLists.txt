find_package(Catch2 REQUIRED)
include(Catch)

# One Catch2 executable per layer; each source file tests one source file of that layer.
add_library(locomod_test_main STATIC test_main.cpp)
target_link_libraries(locomod_test_main PUBLIC Catch2::Catch2)
target_compile_definitions(locomod_test_main PUBLIC
  LOCOMOD_TEST_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared"
  LOCOMOD_TEST_BINARY_DIR="${CMAKE_BINARY_DIR}")

foreach(layer build core sim plugins server fuzz browser python package)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()

# catch_discover_tests cuts a test name at ';' or '"', merges names around an unbalanced '[' or
# ']' into one, and ctest reads a leading '-' as a flag; such tests then "pass" without running.
# Fail loudly instead.
set(catch_executables)
foreach(target test_core test_sim test_plugins test_server test_fuzz)
  if(TARGET ${target})
    list(APPEND catch_executables $<TARGET_FILE:${target}>)
  endif()
endforeach()
add_test(NAME catch_test_names_are_ctest_safe
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_test_names.sh ${catch_executables})

# The README's commands run as written (tests/docs/readme_commands.sh says how long ones are cut).
add_test(NAME readme_commands_run_as_written
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/docs/readme_commands.sh ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(readme_commands_run_as_written PROPERTIES TIMEOUT 900)

# No function over 60 lines in core/, sim/ and server/ (folders being shortened elsewhere are
# reported, not failed: the script's REPORT_ONLY list).
add_test(NAME functions_are_at_most_60_lines
         COMMAND python3 ${CMAKE_SOURCE_DIR}/scripts/check_function_length.py --root ${CMAKE_SOURCE_DIR})
