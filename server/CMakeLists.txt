# server/: everything that knows about processes, job files, HTTP, SQLite and Redis, in rooms
# (cmake/LocomodRooms.cmake). A room includes only the rooms and layers in its DEPENDS:
#
#   execution   a job, its rollouts, and where they run (Executor, LocalPool)
#   training    the PI^BB run and the loop shared by `locomod train` and the job server
#   campaigns   campaign files and their local run (`locomod campaign`)
#   evaluation  `locomod eval` and `locomod view`: plans, runner, reports, pages (web/)
#   cluster     the Redis executor and `locomod worker`
#   deploy      `locomod run` and `locomod sim-robot`: a controller in real time on a robot, safety,
#               online commands, the simulator as a robot; bridges (ros_bridge) implement its links
#   jobs        the job server: job and evaluation services, SQLite stores, weight files, HTTP API, client
#   cli         the locomod executable, which may use every room
find_package(SQLite3 REQUIRED)
pkg_check_modules(HIREDIS REQUIRED IMPORTED_TARGET GLOBAL hiredis)
# Debian builds cpp-httplib as a shared library; its .pc carries the matching defines. GLOBAL:
# the tests use httplib and hiredis themselves.
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)

locomod_room(NAME execution DEPENDS sim core LIBS Threads::Threads)
locomod_room(NAME training DEPENDS execution core)
locomod_room(NAME campaigns DEPENDS training evaluation execution sim core LIBS Threads::Threads)
locomod_room(NAME evaluation DEPENDS execution sim core)
locomod_room(NAME cluster DEPENDS execution core LIBS spdlog::spdlog PkgConfig::HIREDIS)
locomod_room(NAME jobs DEPENDS campaigns training evaluation execution sim core
             LIBS spdlog::spdlog SQLite::SQLite3 PkgConfig::HTTPLIB Threads::Threads)
locomod_room(NAME deploy DEPENDS sim core)
# The ROS 1 bridge of `locomod run` and `locomod sim-robot`, only where Debian's ROS is installed
# (ros-core libroscpp-dev libsensor-msgs-dev libros-rosgraph-msgs-dev libnav-msgs-dev
# libtrajectory-msgs-dev): the rest builds without it.
pkg_check_modules(ROSCPP IMPORTED_TARGET GLOBAL roscpp)
find_path(SENSOR_MSGS_INCLUDE sensor_msgs/JointState.h)
find_path(ROSGRAPH_MSGS_INCLUDE rosgraph_msgs/Clock.h)
find_path(NAV_MSGS_INCLUDE nav_msgs/Odometry.h)
find_path(TRAJECTORY_MSGS_INCLUDE trajectory_msgs/JointTrajectory.h)
if(ROSCPP_FOUND AND SENSOR_MSGS_INCLUDE AND ROSGRAPH_MSGS_INCLUDE AND NAV_MSGS_INCLUDE AND TRAJECTORY_MSGS_INCLUDE)
  set(LOCOMOD_WITH_ROS ON PARENT_SCOPE)
  set(LOCOMOD_WITH_ROS ON)
  locomod_room(NAME ros_bridge DEPENDS deploy sim core)
  target_link_libraries(locomod_ros_bridge PUBLIC PkgConfig::ROSCPP)  # its headers include roscpp
  message(STATUS "ROS 1 found: building the ROS bridge")
else()
  message(STATUS "ROS 1 not found: `locomod run/sim-robot --bridge ros` will say so (docs/deploy.md)")
endif()
include(${CMAKE_SOURCE_DIR}/cmake/embed_dashboard.cmake)
locomod_embed_dashboard(TARGET locomod_jobs PAGE ${CMAKE_CURRENT_SOURCE_DIR}/jobs/dashboard
                        UPLOT ${CMAKE_CURRENT_SOURCE_DIR}/evaluation/web/node_modules/uplot/dist)

file(GLOB loose CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
if(loose)
  message(FATAL_ERROR "server/ holds only rooms; put these in one (server/<room>/): ${loose}")
endif()

# Every room, for the executable and the tests.
add_library(locomod_server INTERFACE)
target_link_libraries(locomod_server INTERFACE locomod_execution locomod_training locomod_campaigns locomod_evaluation
                      locomod_cluster locomod_jobs locomod_deploy)

file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
add_executable(locomod ${cli_sources})
target_link_libraries(locomod PRIVATE locomod_server spdlog::spdlog)
if(LOCOMOD_WITH_ROS)
  target_link_libraries(locomod PRIVATE locomod_ros_bridge)
  target_compile_definitions(locomod PRIVATE LOCOMOD_WITH_ROS=1)
endif()
target_include_directories(locomod PRIVATE ${CMAKE_SOURCE_DIR})
add_dependencies(locomod locomod_plugins)
set_target_properties(locomod PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
locomod_check_includes(NAME cli DIR ${CMAKE_CURRENT_SOURCE_DIR}/cli
                       ALLOWED execution training campaigns evaluation cluster jobs deploy ros_bridge sim core TARGETS locomod)
