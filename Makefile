# The two commands a user needs: `make demo` and `make test`. Both install what is missing first.
JOBS ?= $(shell nproc)
# The default scenario: thesis demo 2, 64 Reynolds-flocking UAVs and three navigators.
SCENARIO ?= scenarios/thesis/demo2.epp
DURATION ?= 60

.PHONY: all deps build build-asan demo test test-asan format format-check tidy fuzz bench clean

all: build

deps:
	@scripts/install-deps.sh

build: deps
	@cmake --preset release >/dev/null
	@cmake --build --preset release -j $(JOBS)

demo: build
	build/bin/aerie run $(SCENARIO) --duration $(DURATION) --realtime --stats build/demo-stats.json --summary build/demo-summary.json --trajectories build/demo-tracks.csv
	@tools/plot_run.py build/demo-tracks.csv build/demo-summary.json -o build/demo

test: build format-check
	ctest --preset release -j $(JOBS)

# The sanitizer tree (clang, asan+ubsan): its tests and the libFuzzer targets in one build.
build-asan: deps
	@cmake --preset asan-ubsan >/dev/null
	@cmake --build --preset asan-ubsan -j $(JOBS)

test-asan: build-asan
	@# The `realtime` tests (multi-process runs paced to the wall clock, a browser) run in the
	@# release suite; under the sanitizers they would mostly wait for the clock.
	ctest --preset asan-ubsan -j $(JOBS) -LE realtime

format:
	@git ls-files '*.cpp' '*.hpp' | xargs -r clang-format -i

format-check: deps
	@scripts/check-format.sh

tidy: build
	@scripts/run-tidy.sh

# The fuzz targets live in the sanitizer tree (build-asan); after `make test-asan` this only
# runs them.
fuzz: deps
	@cmake --preset asan-ubsan >/dev/null
	@cmake --build --preset asan-ubsan -j $(JOBS) --target fuzzers
	@scripts/run-fuzzers.sh $(FUZZ_SECONDS)

bench: build
	@for b in build/bin/bench_*; do [ -x "$$b" ] && "$$b"; done

clean:
	rm -rf build build-debug build-asan build-fuzz
