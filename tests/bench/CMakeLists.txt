# Benchmarks, not tests: their numbers depend on the machine and its load, so nothing here is
# registered with CTest. `cmake --build <build> --target bench_sim` runs the simulation benchmark
# (docs/simulation.md, "Speed").
add_custom_target(bench_sim
  COMMAND $<TARGET_FILE:locomod> bench --threads 2 --seconds 60
  DEPENDS locomod
  USES_TERMINAL
  COMMENT "MORF walking on flat ground: simulated seconds per wall second, 1 and 2 threads")

# The simulator's speed against a revision before a change that must not alter results: outputs
# checked byte for byte, then both timed alternately (docs/simulation.md, "Speed").
# `cmake --build <build> --target bench_sim_speed` compares with b34ab3e, the last commit without the speed work (db3a65d plus the tilt_max_deg metric, which adds a key to every rollout --json).
add_custom_target(bench_sim_speed
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench_sim_speed.sh b34ab3e $<TARGET_FILE:locomod>
  DEPENDS locomod locomod_plugins
  USES_TERMINAL
  COMMENT "Simulator speed before and after, outputs identical: physics steps per CPU second, training CPU time")

# Job server: per-iteration overhead (local pool, Redis) and worker scaling (docs/server.md).
# `cmake --build <build> --target bench_server_run`; the Redis part needs LOCOMOD_TEST_REDIS_URL.
add_executable(bench_server bench_server.cpp)
target_link_libraries(bench_server PRIVATE locomod_server spdlog::spdlog PkgConfig::HTTPLIB)
target_compile_definitions(bench_server PRIVATE LOCOMOD_TEST_BINARY_DIR="${CMAKE_BINARY_DIR}")
add_dependencies(bench_server locomod locomod_plugins)
add_custom_target(bench_server_run COMMAND $<TARGET_FILE:bench_server> DEPENDS bench_server USES_TERMINAL)

# One full base learning run (100 iterations x 8 rollouts x 6 s) against issue 4's 60 s wall
# (docs/results.md). `cmake --build <build> --target bench_training`.
add_custom_target(bench_training
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench_training.sh $<TARGET_FILE:locomod>
  DEPENDS locomod locomod_plugins
  USES_TERMINAL
  COMMENT "Base learning run: wall time and simulated seconds per wall second")

# HTTP API: GET /health and GET / while 1,000 idle, 500 streaming and 300 slow clients wait
# (docs/server.md, "Connections").
# `cmake --build <build> --target bench_http_run`.
add_executable(bench_http bench_http.cpp)
target_link_libraries(bench_http PRIVATE locomod_server spdlog::spdlog PkgConfig::HTTPLIB)
target_compile_definitions(bench_http PRIVATE LOCOMOD_TEST_BINARY_DIR="${CMAKE_BINARY_DIR}")
add_dependencies(bench_http locomod_plugins)
add_custom_target(bench_http_run COMMAND $<TARGET_FILE:bench_http> DEPENDS bench_http USES_TERMINAL)

# The whole MORF campaign against the same jobs run one after another, both checked bit for bit
# against weights/morf/ (docs/campaigns.md, "Speed"). `cmake --build <build> --target bench_campaign`.
add_custom_target(bench_campaign
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench_campaign.sh $<TARGET_FILE:locomod>
  DEPENDS locomod locomod_plugins
  USES_TERMINAL
  COMMENT "MORF campaign: wall time and simulated seconds per wall second, against sequential train")

# Hardware in the loop against in-process evaluation, and the runtime's timing at 60 Hz for 120 s
# (docs/deploy.md). Need ROS (roscore) and a build with the ROS bridge.
add_custom_target(bench_hil
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench_hil.sh $<TARGET_FILE:locomod>
  DEPENDS locomod locomod_plugins
  USES_TERMINAL
  COMMENT "Primitive course through ROS (sim-robot + run) against in-process, 10 seeds, two cases")
add_custom_target(bench_deploy_timing
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench_deploy_timing.sh $<TARGET_FILE:locomod>
  DEPENDS locomod locomod_plugins
  USES_TERMINAL
  COMMENT "locomod run at 60 Hz for 10 min beside two busy processes: deadline misses, lateness and compute")

# The largest robot files under the body limit, refused: milliseconds and memory growth
# (docs/robots.md, "Bounds"). `cmake --build <build> --target bench_robot_file_run`.
add_executable(bench_robot_file bench_robot_file.cpp)
target_link_libraries(bench_robot_file PRIVATE locomod_sim)
add_custom_target(bench_robot_file_run COMMAND $<TARGET_FILE:bench_robot_file> DEPENDS bench_robot_file USES_TERMINAL)
# Refusals by cost: the largest plans and campaigns under the body limit against `locomod serve`,
# time to the 400 and the server's peak memory growth (docs/server.md, "Limits").
# `cmake --build <build> --target bench_refusals_run`.
add_executable(bench_refusals bench_refusals.cpp)
target_link_libraries(bench_refusals PRIVATE locomod_server PkgConfig::HTTPLIB)
target_compile_definitions(bench_refusals PRIVATE LOCOMOD_TEST_BINARY_DIR="${CMAKE_BINARY_DIR}")
add_dependencies(bench_refusals locomod locomod_plugins)
add_custom_target(bench_refusals_run COMMAND $<TARGET_FILE:bench_refusals> DEPENDS bench_refusals USES_TERMINAL)

# roslaunch of the shipped HIL launch file (docs/deploy.md). `cmake --build <build> --target bench_launch_hil`.
add_custom_target(bench_launch_hil
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench_launch_hil.sh $<TARGET_FILE:locomod>
  DEPENDS locomod locomod_plugins
  USES_TERMINAL
  COMMENT "roslaunch of launch/morf_hil.launch: MORF on the primitive course to the goal")

# Rollouts from two Python threads against one (docs/python.md): the GIL released.
if(TARGET locomod_python)
  add_custom_target(bench_python_threads
    COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${CMAKE_BINARY_DIR}/python
            ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bench_python_threads.py 8
    WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} DEPENDS locomod_python USES_TERMINAL)
endif()

# GET /jobs over 10,000 stored jobs: one page of 50 per kind of filter, against 50 ms
# (docs/server.md, "Queries"). `cmake --build <build> --target bench_job_queries_run`.
add_executable(bench_job_queries bench_job_queries.cpp)
target_link_libraries(bench_job_queries PRIVATE locomod_server spdlog::spdlog PkgConfig::HTTPLIB)
target_compile_definitions(bench_job_queries PRIVATE LOCOMOD_TEST_BINARY_DIR="${CMAKE_BINARY_DIR}")
add_dependencies(bench_job_queries locomod_plugins)
add_custom_target(bench_job_queries_run COMMAND $<TARGET_FILE:bench_job_queries> DEPENDS bench_job_queries USES_TERMINAL)
