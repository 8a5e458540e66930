# The two commands of the README. Both install missing Debian packages first.
# build/ is the tests' build (assertions armed); build-release/ is what users run (demo, bench):
# -O3 -DNDEBUG, no -march flags (SIMD kernels pick the CPU's best ISA at run time).
BUILD       ?= build
BUILD_ASAN  ?= build-asan
BUILD_RELEASE ?= build-release
BUILD_FUZZ  ?= build-fuzz
# make fuzz: seconds each fuzz target runs, or total:N for N seconds of wall time shared by all
# targets however many cores run them (.ci/run: total:300, 60 s a target on two cores).
FUZZ_SECONDS ?= 30
JOBS        ?= $(shell nproc)
# CI and developers: make test WERROR=ON (warnings are errors); a user's build never is.
WERROR      ?= OFF

.PHONY: all deps deps-bench build release demo test sanitize fuzz-deps fuzz bench clean

all: build

deps:
	@bash scripts/install-deps.sh

# The benchmark's peers as well (Mesa's OSMesa for the llvmpipe comparison, Embree).
deps-bench:
	@bash scripts/install-deps.sh bench

# Release with assertions: -O2 without -DNDEBUG, so every assert in the pipeline stays armed.
$(BUILD)/build.ninja: | deps
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=RelWithAsserts -DCANDELA_WERROR=$(WERROR)

build: deps $(BUILD)/build.ninja
	cmake --build $(BUILD) -j $(JOBS)

# Release: -O3 -DNDEBUG (CMake's Release), tests not built.
$(BUILD_RELEASE)/build.ninja: | deps
	cmake -S . -B $(BUILD_RELEASE) -G Ninja -DCMAKE_BUILD_TYPE=Release -DCANDELA_TESTS=OFF -DCANDELA_WERROR=$(WERROR)

release: deps $(BUILD_RELEASE)/build.ninja
	cmake --build $(BUILD_RELEASE) -j $(JOBS)

demo: release
	$(BUILD_RELEASE)/candela render -o demo.png --stats
	@echo "wrote demo.png"

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

# Address and undefined-behaviour sanitizers over the whole test suite. Without MPI: OpenMPI's
# own allocations at exit read as leaks to LeakSanitizer (the MPI tests run in `make test`).
$(BUILD_ASAN)/build.ninja: | deps
	cmake -S . -B $(BUILD_ASAN) -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCANDELA_SANITIZE=ON -DCANDELA_BENCH=OFF -DCANDELA_MPI=OFF -DCANDELA_WERROR=$(WERROR)

sanitize: deps $(BUILD_ASAN)/build.ninja
	cmake --build $(BUILD_ASAN) -j $(JOBS)
	cd $(BUILD_ASAN) && ctest --output-on-failure -j $(JOBS)

# Reconfigured first, so that a build folder set up before OSMesa was installed finds it now.
bench: deps-bench $(BUILD_RELEASE)/build.ninja
	cmake $(BUILD_RELEASE) > /dev/null
	cmake --build $(BUILD_RELEASE) -j $(JOBS)
	$(BUILD_RELEASE)/candela bench --vs-llvmpipe

# libFuzzer targets of every parser (tests/fuzz), in a clang build of their own, each run for
# FUZZ_SECONDS; any finding fails. The seed corpora are built at run time (run_fuzzers.sh).
$(BUILD_FUZZ)/build.ninja: | fuzz-deps
	cmake -S . -B $(BUILD_FUZZ) -G Ninja -DCMAKE_BUILD_TYPE=RelWithAsserts -DCMAKE_CXX_COMPILER=clang++-14 -DCANDELA_FUZZ=ON -DCANDELA_TESTS=OFF -DCANDELA_BENCH=OFF -DCANDELA_PYTHON=OFF -DCANDELA_MPI=OFF -DCANDELA_WERROR=$(WERROR)

fuzz-deps:
	@bash scripts/install-deps.sh fuzz

fuzz: fuzz-deps $(BUILD_FUZZ)/build.ninja
	cmake --build $(BUILD_FUZZ) -j $(JOBS) --target fuzzers
	bash tests/fuzz/run_fuzzers.sh $(BUILD_FUZZ) $(FUZZ_SECONDS) $(JOBS) $(BUILD)

clean:
	rm -rf $(BUILD) $(BUILD_ASAN) $(BUILD_RELEASE) $(BUILD_FUZZ)

# Developer and CI checks: formatting (.clang-format), and the build configurations other than
# the test and sanitizer builds (GCC and Clang, Release by default; CONFIGS="gcc-debug ...").
.PHONY: dev-deps format format-check build-matrix
dev-deps:
	@bash scripts/install-deps.sh dev

format: dev-deps
	@bash scripts/check-format.sh --fix

format-check: dev-deps
	@bash scripts/check-format.sh

CONFIGS ?= gcc-release clang-release
build-matrix: dev-deps
	bash scripts/build-matrix.sh $(CONFIGS)
