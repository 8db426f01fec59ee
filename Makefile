# ObjIK quick start: `make run` and `make test` (CONTRACT.md). Each installs
# the missing Debian packages, builds, and runs.
BUILD       ?= build
ASAN_BUILD  ?= build-asan
JOBS        ?= $(shell nproc)
CMAKE_FLAGS ?=

.PHONY: all deps build build-asan run test test-release test-asan view bench format clean baseline

all: build

deps:
	@bash tools/install_deps.sh

$(BUILD)/CMakeCache.txt: | deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

build: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS)

$(ASAN_BUILD)/CMakeCache.txt: | deps
	cmake -S . -B $(ASAN_BUILD) -DCMAKE_BUILD_TYPE=Debug -DOBJIK_SANITIZE=ON \
	  -DOBJIK_BUILD_BENCH=OFF $(CMAKE_FLAGS)

build-asan: deps $(ASAN_BUILD)/CMakeCache.txt
	cmake --build $(ASAN_BUILD) -j $(JOBS)

# The default experiment suite, then a picture of the default scene.
run: build
	$(BUILD)/bin/objik run all
	mkdir -p results/latest
	EGL_PLATFORM=surfaceless $(BUILD)/bin/objik view scenes/table.xml --headless \
	  --frames 60 --screenshot results/latest/table.png

test: test-release test-asan

test-release: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# The sanitizer pass skips the long seeded system runs (whole suites and the
# regression comparisons, several minutes under ASan); they run in the
# Release pass, and the same driver code runs under ASan in the drivers'
# smoke tests.
ASAN_SKIP ?= Cli.RunAllRuns|Regression.IsNotWorseThanItsBaseline|CatchExperiment.MatchesTheBaselineSummary

test-asan: build-asan
	cd $(ASAN_BUILD) && ASAN_OPTIONS=$${ASAN_OPTIONS:-detect_leaks=1} \
	  LSAN_OPTIONS=suppressions=$(CURDIR)/tools/lsan.supp \
	  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  ctest --output-on-failure -j $(JOBS) -E '$(ASAN_SKIP)'

view: build
	$(BUILD)/bin/objik view scenes/table.xml

bench: build
	$(BUILD)/bin/objik_bench

format:
	clang-format -i $$(git ls-files '*.cc' '*.h')

clean:
	rm -rf $(BUILD) $(ASAN_BUILD)

# Rewrites the regression baselines (results/baseline/*.summary.json) from
# the small seeded runs that tests/experiments/regression_test.cc repeats.
# Deliberate: run it only when a change in the figures is intended.
baseline: build
	$(BUILD)/bin/objik run reach --trials 20 --seed 1 --out results/baseline
	$(BUILD)/bin/objik run jitter --trials 1 --seed 1 --out results/baseline
	$(BUILD)/bin/objik run track --trials 6 --seed 1 --out results/baseline
	$(BUILD)/bin/objik run catch --trials 10 --seed 1 --out results/baseline
	cd results/baseline && rm -f *.csv *.gp *.png REPORT.md
