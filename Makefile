# The two front-door commands: `make run` (main job) and `make test` (all tests).
BUILD ?= build
JOBS ?= $(shell nproc)
LOCOMOD = $(BUILD)/locomod

.PHONY: deps build run test bench clean

deps:
	bash scripts/install-deps.sh

build: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release
	cmake --build $(BUILD) -j $(JOBS)

# Main job: list the behaviours, then show the published-weight controller demo.
run: build
	$(LOCOMOD) plugins

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

bench: build
	$(LOCOMOD) bench --threads 2

clean:
	rm -rf $(BUILD)
