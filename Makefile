# The two commands of the README. Both install missing Debian packages first.
BUILD       ?= build
BUILD_ASAN  ?= build-asan
JOBS        ?= $(shell nproc)
# CI and developers: make test WERROR=ON (warnings are errors); a user's build never is.
WERROR      ?= OFF

.PHONY: all deps build demo test sanitize bench clean

all: build

deps:
	@bash scripts/install-deps.sh

# Release with assertions: -O2 without -DNDEBUG, so every assert in the pipeline stays armed.
$(BUILD)/build.ninja: | deps
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=RelWithAsserts -DCANDELA_WERROR=$(WERROR)

build: deps $(BUILD)/build.ninja
	cmake --build $(BUILD) -j $(JOBS)

demo: build
	$(BUILD)/candela render -o demo.png --stats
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

# Embree, the ray tracer's benchmark peer, is optional: installed here, found by CMake when present.
bench: build
	@bash scripts/install-deps.sh bench || echo "bench: Embree not installed; the ray tracer runs without its peer" >&2
	cmake $(BUILD) > /dev/null
	cmake --build $(BUILD) -j $(JOBS)
	$(BUILD)/candela bench

clean:
	rm -rf $(BUILD) $(BUILD_ASAN)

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
