# Fuzz tests: seeded and bounded (under a minute), over every parser of outside input and the
# job server's HTTP API.
add_executable(test_fuzz test_fuzz_inputs.cpp)
target_link_libraries(test_fuzz PRIVATE locomod_server locomod_test_main)
target_compile_definitions(test_fuzz PRIVATE LOCOMOD_TEST_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(test_fuzz locomod_plugins)
catch_discover_tests(test_fuzz)
