# Every tests/server/test_*.cpp tests one source file of server/.
file(GLOB server_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
# The command line's helpers live in the locomod executable, not in a library.
add_executable(test_server ${server_test_sources} ${CMAKE_SOURCE_DIR}/server/cli/option_checks.cpp
               ${CMAKE_SOURCE_DIR}/server/cli/terminal_commands.cpp)
# zlib: test_http_api.cpp sends gzip bodies (httplib inflates them before the size check).
find_package(ZLIB REQUIRED)
# httplib and hiredis: the tests talk HTTP and Redis themselves too (the rooms link them privately).
target_link_libraries(test_server PRIVATE locomod_server locomod_test_main ZLIB::ZLIB PkgConfig::HTTPLIB
                      PkgConfig::HIREDIS)
target_compile_definitions(test_server PRIVATE LOCOMOD_TEST_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# The end-to-end tests start the locomod executable (serve, worker, client commands).
add_dependencies(test_server locomod_plugins locomod)
get_property(plugin_fixtures GLOBAL PROPERTY LOCOMOD_PLUGIN_FIXTURES)  # test_plugin_isolation.cpp loads them
add_dependencies(test_server ${plugin_fixtures})
# The ROS bridge's own tests, and the hardware-in-the-loop sessions, where it is built.
if(LOCOMOD_WITH_ROS)
  target_link_libraries(test_server PRIVATE locomod_ros_bridge)
  target_compile_definitions(test_server PRIVATE LOCOMOD_TEST_WITH_ROS=1)
endif()
catch_discover_tests(test_server)
