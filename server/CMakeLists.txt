# server/: everything that knows about processes, job files, HTTP, SQLite and Redis.
file(GLOB server_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(locomod_server STATIC ${server_sources})
find_package(SQLite3 REQUIRED)
pkg_check_modules(HIREDIS REQUIRED IMPORTED_TARGET hiredis)
# Debian builds cpp-httplib as a shared library; its .pc carries the matching defines.
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
target_link_libraries(locomod_server PUBLIC locomod_sim locomod_core spdlog::spdlog SQLite::SQLite3 PkgConfig::HIREDIS
                      PkgConfig::HTTPLIB Threads::Threads)

file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(locomod ${cli_sources})
target_link_libraries(locomod PRIVATE locomod_server)
target_include_directories(locomod PRIVATE ${CMAKE_SOURCE_DIR})
add_dependencies(locomod locomod_plugins)
set_target_properties(locomod PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
