# Benchmarks, not tests: their numbers depend on the machine and its load, so nothing here is
# registered with CTest. `cmake --build <build> --target bench_sim` runs the simulation benchmark
# (docs/simulation.md, "Speed").
add_custom_target(bench_sim
  COMMAND $<TARGET_FILE:locomod> bench --threads 2 --seconds 60
  DEPENDS locomod
  USES_TERMINAL
  COMMENT "MORF walking on flat ground: simulated seconds per wall second, 1 and 2 threads")
