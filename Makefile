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

# Until the daemon exists, the main job is a short open-loop mission of the
# default LAUV through the analysis tool: 60 s at cruise thrust with a dive
# command on the elevator, printing where the vehicle ends up.
run: build-release
	build/release/tools/lauvsim simulate --vehicle config/vehicles/lauv.yaml \
	  --duration 60 --thrust 8.5 --fins 0,0.1,0,0.1 --initial z=2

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
