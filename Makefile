# Two commands do all the set-up on a fresh Debian 12 machine: `make demo` and `make test`.
DEB_PACKAGES := build-essential cmake pkg-config git libcli11-dev libtomlplusplus-dev nlohmann-json3-dev \
                libfmt-dev libgtest-dev libgmock-dev libbenchmark-dev libsqlite3-dev sqlite3 libopenmpi-dev openmpi-bin \
                python3 python3-numpy python3-matplotlib \
                libxxhash-dev zlib1g-dev python3-xxhash python3-vtk9 python3-dev pybind11-dev python3-pandas python3-pytest \
                xvfb xauth util-linux
# Only for the coverage-guided fuzzing of the readers (`make fuzz`), not for `make test`.
FUZZ_PACKAGES := clang libclang-rt-14-dev libomp-dev
FUZZ_SECONDS ?= 600
BIN := build/bin/dustagg
JOBS ?= 2

.PHONY: all deps build demo test bench validation fuzz sanitize clean

all: build

deps:
	@./tools/ensure_deps.sh $(DEB_PACKAGES)

build: deps
	@cmake --preset release >/dev/null
	@cmake --build --preset release -j $(JOBS)

demo: build
	@./tools/demo.sh

test: build
	@ctest --preset release -j $(JOBS)

bench: build
	@$(BIN) bench --threads 2

validation: build
	@ctest --test-dir build -L validation --output-on-failure

# The unit and physics tiers under the address and undefined-behaviour sanitizers (preset asan, in
# build-asan; CUDA off: the sanitizers do not see device code). Any report fails the test.
SANITIZE_ENV := ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=1 \
                UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
sanitize: deps
	@cmake --preset asan -DDUSTAGG_CUDA=OFF >/dev/null
	@cmake --build build-asan -j $(JOBS) --target test_unit test_physics
	@$(SANITIZE_ENV) ctest --test-dir build-asan -L '^(unit|physics)$$' -j $(JOBS) --output-on-failure

fuzz: deps
	@./tools/ensure_deps.sh $(FUZZ_PACKAGES)
	@nice -n 19 validation/fuzz/run.sh $(FUZZ_SECONDS)

clean:
	rm -rf build build-debug build-asan build-fuzz
