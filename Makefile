# The two commands of the README, and a few helpers. Each installs what it needs first.
JOBS ?= $(shell nproc)

.PHONY: run test format test-asan test-isa fuzz fuzz-ci bench deps build clean

deps:
	bash scripts/install-deps.sh

build: deps
	cmake --preset release >/dev/null
	cmake --build --preset release -j $(JOBS)

# The main job: the default experiment and a readable report in results/.
run: build
	bash scripts/run-default.sh build/release/replan results

# Build and run every test.
test: build
	ctest --preset release -j $(JOBS)

# The same tests under AddressSanitizer and UndefinedBehaviorSanitizer (clang 14, build/asan),
# with every fuzz target's seeds and regressions replayed (tests fuzz.*).
test-asan:
	bash scripts/install-deps.sh --clang
	cmake --preset asan >/dev/null
	cmake --build --preset asan -j $(JOBS)
	ctest --preset asan -j $(JOBS)

# The collision tests built for x86-64-v3 and as a portable build (every SIMD kernel).
test-isa: deps
	bash scripts/test-isa-levels.sh $(JOBS)

# The fuzz targets (the asan build: clang 14, ASan + UBSan; docs/fuzzing.md): regressions
# replayed, then each target fuzzed for 300 s (fuzz) or FUZZ_SECONDS (fuzz-ci), JOBS at a time.
FUZZ_SECONDS ?= 20
fuzz:
	bash scripts/install-deps.sh --clang
	bash scripts/fuzz.sh 300 $(JOBS)

fuzz-ci:
	bash scripts/install-deps.sh --clang
	bash scripts/fuzz.sh $(FUZZ_SECONDS) $(JOBS)

# Formats the C++ sources with .clang-format (the test lint.clang_format checks it).
format: deps
	bash scripts/format.sh

bench: build
	build/release/bench/replan_bench

clean:
	rm -rf build
