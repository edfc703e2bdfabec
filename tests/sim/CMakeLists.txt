# Every tests/sim/test_*.cpp tests one source file of sim/.
file(GLOB sim_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(test_sim ${sim_test_sources})
target_link_libraries(test_sim PRIVATE locomod_sim locomod_test_main)
catch_discover_tests(test_sim)
add_dependencies(test_sim locomod_plugins)  # the controller assembly tests load the shipped plugins
