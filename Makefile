# manitour — the two entry points are `make demo` and `make test`.
# Each installs the Debian packages it needs (once), configures and builds into build/, then runs.
BUILD_DIR   ?= build
ASAN_DIR    ?= build/asan
TSAN_DIR    ?= build/tsan
JOBS        ?= $(shell nproc)
CMAKE_FLAGS ?=

.PHONY: all deps configure build demo test test-asan test-tsan bench clean format check-format tidy fuzz fuzz-smoke fuzz-build

all: build

deps:
	@tools/install_deps.sh

$(BUILD_DIR)/build.ninja: | deps
	cmake -S . -B $(BUILD_DIR) -G Ninja -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

configure: deps $(BUILD_DIR)/build.ninja

build: configure
	cmake --build $(BUILD_DIR) -j $(JOBS)

demo: build
	$(BUILD_DIR)/manitour demo

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS) --timeout 900

$(ASAN_DIR)/build.ninja: | deps
	cmake -S . -B $(ASAN_DIR) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMANITOUR_SANITIZE=ON $(CMAKE_FLAGS)

test-asan: deps $(ASAN_DIR)/build.ninja
	cmake --build $(ASAN_DIR) -j $(JOBS)
	cd $(ASAN_DIR) && ASAN_OPTIONS=detect_leaks=0 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
	  ctest --output-on-failure -j $(JOBS) --timeout 1800

# ThreadSanitizer on the tests that run the multi-threaded parts: the GTSP solver's threads and
# memetic population, IK batches (TBB), the parallel GTSP matrix fill, per-stop part-aware costing
# and motion-feedback re-costing, the parallel motion planning of a whole plan (pipeline), and the
# video writer's encoder thread.
TSAN_TESTS ?= gtsp_solver_test gtsp_memetic_test ik_solver_test arc_costs_test part_aware_cost_test \
              motion_feedback_test pipeline_test sim_video_test
$(TSAN_DIR)/build.ninja: | deps
	cmake -S . -B $(TSAN_DIR) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DMANITOUR_TSAN=ON $(CMAKE_FLAGS)

# Run from the source folder, as ctest does; the commands the tests start are the TSan manitour and
# stop on a report too (halt_on_error). LP_NUM_THREADS=0: llvmpipe rasterises in the calling thread
# (its own threads synchronise inside the uninstrumented libOSMesa, which TSan cannot see). TBB is
# not instrumented either: planner/common/parallel.h runs ParallelFor on plain threads under TSan.
test-tsan: deps $(TSAN_DIR)/build.ninja
	cmake --build $(TSAN_DIR) -j $(JOBS) --target manitour $(TSAN_TESTS)
	for t in $(TSAN_TESTS); do \
	  LP_NUM_THREADS=0 TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 \
	    $(TSAN_DIR)/$$t --gtest_brief=1 || exit 1; done

# libFuzzer targets of tests/fuzz (clang, ASan + UBSan) in their own build folder; `make fuzz` runs
# each for FUZZ_SECONDS on its corpus, `make fuzz-smoke` for a few seconds (CI).
FUZZ_DIR           ?= build/fuzz
FUZZ_SECONDS       ?= 60
FUZZ_SMOKE_SECONDS ?= 5

$(FUZZ_DIR)/build.ninja:
	@tools/install_deps.sh fuzz
	CC=clang CXX=clang++ cmake -S . -B $(FUZZ_DIR) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DMANITOUR_FUZZ=ON -DMANITOUR_WERROR=OFF $(CMAKE_FLAGS)

fuzz-build: $(FUZZ_DIR)/build.ninja
	cmake --build $(FUZZ_DIR) -j $(JOBS) --target fuzz_all

fuzz: fuzz-build
	tests/fuzz/run.sh $(FUZZ_DIR) $(FUZZ_SECONDS)

fuzz-smoke: fuzz-build
	tests/fuzz/run.sh $(FUZZ_DIR) $(FUZZ_SMOKE_SECONDS)

bench: build
	$(BUILD_DIR)/manitour bench gtsp --help >/dev/null

clean:
	rm -rf $(BUILD_DIR)

format:
	clang-format -i $$(git ls-files '*.h' '*.cc')

check-format:
	@tools/check_format.sh

# clang-tidy with .clang-tidy's checks on the libraries (planner/, sim/): ~10 minutes on 2 cores.
tidy: build
	@tools/install_deps.sh tidy
	run-clang-tidy-14 -p $(BUILD_DIR) -j $(JOBS) -quiet '$(CURDIR)/(planner|sim)/.*\.cc$$' 2>&1 | \
	  tee $(BUILD_DIR)/tidy.log | grep -E 'warning:|error:' | sort -u; \
	! grep -qE 'warning:|error:' $(BUILD_DIR)/tidy.log
