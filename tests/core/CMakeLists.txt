# Every tests/core/test_*.cpp tests one source file of core/.
file(GLOB core_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(test_core ${core_test_sources})
target_link_libraries(test_core PRIVATE locomod_core locomod_test_main)
catch_discover_tests(test_core)

# Hidden from discovery and run on its own with a timeout: a parse that grows with the square
# of an array's length (nlohmann's callback parser did) never ends instead of failing a check.
add_test(NAME json_intake_million_objects COMMAND test_core "[json_intake_scale]")
set_tests_properties(json_intake_million_objects PROPERTIES TIMEOUT 120)
