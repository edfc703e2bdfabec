# Every tests/core/test_*.cpp tests one source file of core/.
file(GLOB core_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(test_core ${core_test_sources})
target_link_libraries(test_core PRIVATE locomod_core locomod_test_main)
catch_discover_tests(test_core)
