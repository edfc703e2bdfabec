# The two front-door commands: `make run` (main job) and `make test` (all tests).
BUILD ?= build
JOBS ?= $(shell nproc)
LOCOMOD = $(BUILD)/locomod

.PHONY: deps build run test bench package clean

deps:
	bash scripts/install-deps.sh

build: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release
	cmake --build $(BUILD) -j $(JOBS)

# Main job: learn a base controller from locomod's neutral stance (100 PI^BB iterations, about
# a minute on 2 cores), then evaluate it on seeds never used in training.
run: build
	$(LOCOMOD) train jobs/morf/base-from-stance.json --out out/base
	$(LOCOMOD) eval plans/base.json --out out/eval/base

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# Benchmarks (not tests): simulation speed on 1 and 2 threads and against the commit before the speed work, one full base learning run, and
# the job server's per-iteration overhead and worker scaling (Redis part with LOCOMOD_TEST_REDIS_URL),
# /health's latency while 1,800 clients wait, the largest plans, campaigns and robot files refused,
# and the deployment through ROS
# (hardware in the loop against in-process, and the runtime's timing at 60 Hz).
bench: build
	cmake --build $(BUILD) --target bench_sim bench_sim_speed bench_training bench_server_run bench_http_run bench_job_queries_run bench_refusals_run \
	  bench_robot_file_run bench_campaign bench_hil bench_deploy_timing bench_python_threads

# The Debian package (docs/install.md): $(BUILD)/locomod_<version>_<arch>.deb.
package: build
	cd $(BUILD) && cpack

clean:
	rm -rf $(BUILD)
