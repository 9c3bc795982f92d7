# Two commands do all the set-up on a fresh Debian 12 machine: `make demo` and `make test`.
DEB_PACKAGES := build-essential cmake pkg-config git libcli11-dev libtomlplusplus-dev nlohmann-json3-dev \
                libfmt-dev libgtest-dev libgmock-dev libbenchmark-dev libsqlite3-dev sqlite3 libopenmpi-dev openmpi-bin \
                python3 python3-numpy python3-matplotlib \
                libxxhash-dev zlib1g-dev python3-xxhash python3-vtk9 python3-dev pybind11-dev python3-pandas python3-pytest \
                python3-gsd xvfb xauth util-linux
# Only for the validation tests (`make validation`): ParaView's pvbatch (tests/validation/paraview_frames.sh),
# 440 MB with its Qt and codecs, which `make test` does not need. python3-paraview conflicts with python3-vtk9 and
# ships its own vtkmodules (VTK 9.2), which serves the project's VTK uses as well: where it is installed, `make deps`
# does not ask for python3-vtk9 (which would remove it).
VALIDATION_PACKAGES := python3-paraview xvfb
HAVE_PARAVIEW := $(shell dpkg-query -W -f='$${Status}' python3-paraview 2>/dev/null | grep -q 'install ok installed' && echo yes)
DEPS := $(if $(HAVE_PARAVIEW),$(filter-out python3-vtk9,$(DEB_PACKAGES)),$(DEB_PACKAGES))
# Only for the coverage-guided fuzzing of the readers (`make fuzz`), not for `make test`.
FUZZ_PACKAGES := clang libclang-rt-14-dev libomp-dev
FUZZ_SECONDS ?= 600
BIN := build/bin/dustagg
JOBS ?= 2

.PHONY: all deps build demo test bench validation fuzz clean

all: build

deps:
	@./tools/ensure_deps.sh $(DEPS)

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
	@./tools/ensure_deps.sh $(VALIDATION_PACKAGES)
	@ctest --test-dir build -L validation --output-on-failure

fuzz: deps
	@./tools/ensure_deps.sh $(FUZZ_PACKAGES)
	@nice -n 19 validation/fuzz/run.sh $(FUZZ_SECONDS)

clean:
	rm -rf build build-debug build-asan build-fuzz
