cmake_minimum_required(VERSION 3.16)
project(locomod VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O2")
add_compile_options(-Wall -Wextra)

find_package(Threads REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(nlohmann_json REQUIRED)
find_package(spdlog REQUIRED)
find_package(PkgConfig REQUIRED)
# Debian's BulletConfig.cmake carries broken relative paths.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet)
pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)

# Where the built plugins land; the loader searches here first, then LOCOMOD_PLUGIN_PATH.
set(LOCOMOD_PLUGIN_DIR ${CMAKE_BINARY_DIR}/plugins)
# Robots, scenes and weights are read from the source tree unless LOCOMOD_HOME says otherwise.
set(LOCOMOD_HOME_DIR ${CMAKE_SOURCE_DIR})

# The layers: core <- sim <- server's rooms (server/CMakeLists.txt) <- the locomod command;
# plugins see core only. The build fails on an include against that order.
include(cmake/LocomodRooms.cmake)
add_subdirectory(core)
add_subdirectory(plugins)
add_subdirectory(sim)
locomod_check_includes(NAME core DIR ${CMAKE_SOURCE_DIR}/core ALLOWED TARGETS locomod_core)
locomod_check_includes(NAME sim DIR ${CMAKE_SOURCE_DIR}/sim ALLOWED core TARGETS locomod_sim)
get_property(plugin_names GLOBAL PROPERTY LOCOMOD_PLUGIN_NAMES)
set(plugin_libraries)
foreach(name ${plugin_names})
  if(TARGET locomod_plugin_${name})  # a behaviour with code; the others are a manifest only
    list(APPEND plugin_libraries locomod_plugin_${name})
  endif()
endforeach()
locomod_check_includes(NAME plugins DIR ${CMAKE_SOURCE_DIR}/plugins ALLOWED core TARGETS ${plugin_libraries})
add_subdirectory(server)
add_subdirectory(python)

include(cmake/LocomodInstall.cmake)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
