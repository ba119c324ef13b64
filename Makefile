# The README's two commands, and the steps they are made of.
#   make run    build (release) and run the main job
#   make test   install what is missing, build from scratch, run every test,
#               then the same tests under ASan+UBSan, and the concurrency tests under TSan
SHELL := /bin/bash
.DEFAULT_GOAL := build

CMAKE ?= cmake
CTEST ?= ctest

.PHONY: deps build run test test-release test-asan test-tsan bench format format-check clean

deps:
	@scripts/install-deps

build-%: deps
	$(CMAKE) --preset $* >/dev/null
	$(CMAKE) --build --preset $*

build: build-release

# The main job: the daemon on the default configuration (one LAUV, 100 Hz
# real-time loop, degrading gracefully where SCHED_FIFO is not allowed) flying
# the short scenario config/scenarios/dive.yaml, then printing its summary.
RUN_DURATION ?= 35
run: deps
	$(CMAKE) --preset release >/dev/null
	$(CMAKE) --build --preset release --target lauvsimd
	build/release/daemon/lauvsimd --config config/lauvsimd.yaml \
	  --scenario config/scenarios/dive.yaml --duration $(RUN_DURATION)

test-release: build-release
	$(CTEST) --preset release -j2

test-asan: build-asan
	$(CTEST) --preset asan -j2

test-tsan: build-tsan
	$(CTEST) --preset tsan -j2

test: test-release test-asan test-tsan

bench: build-release
	build/release/bench/lauvsim-bench

format:
	git ls-files '*.cpp' '*.hpp' | xargs clang-format -i

format-check:
	git ls-files '*.cpp' '*.hpp' | xargs clang-format --dry-run --Werror

clean:
	rm -rf build
