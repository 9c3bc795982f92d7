# Two commands do all the set-up on a fresh Debian 12 machine: `make demo` and `make test`.
DEB_PACKAGES := build-essential cmake pkg-config git libcli11-dev libtomlplusplus-dev nlohmann-json3-dev \
                libfmt-dev libgtest-dev libgmock-dev libbenchmark-dev libsqlite3-dev sqlite3 libopenmpi-dev openmpi-bin \
                python3 python3-numpy python3-matplotlib \
                libxxhash-dev zlib1g-dev python3-xxhash python3-vtk9 python3-dev pybind11-dev python3-pandas python3-pytest \
                python3-gsd xvfb xauth util-linux
# Only for the validation tests (`make validation`): ParaView's pvbatch (tests/validation/paraview_frames.sh), 440 MB
# with its Qt and codecs, which `make test` does not need. Its Python modules (python3-paraview) conflict with
# python3-vtk9 (both ship vtkmodules), so they are unpacked into build/paraview-python, which the test puts on
# PYTHONPATH, instead of installed over python3-vtk9.
VALIDATION_PACKAGES := paraview xvfb xauth
PARAVIEW_PYTHON := build/paraview-python
# Only for the coverage-guided fuzzing of the readers (`make fuzz`), not for `make test`.
FUZZ_PACKAGES := clang libclang-rt-14-dev libomp-dev
FUZZ_SECONDS ?= 600
BIN := build/bin/dustagg
JOBS ?= 2

.PHONY: all deps build demo test bench validation fuzz clean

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

validation: build $(PARAVIEW_PYTHON)
	@ctest --test-dir build -L validation --output-on-failure

$(PARAVIEW_PYTHON):
	@./tools/ensure_deps.sh $(VALIDATION_PACKAGES)
	@d=$$(mktemp -d) && chmod 755 $$d && (cd $$d && apt-get download -qq python3-paraview) && dpkg-deb -x $$d/python3-paraview_*.deb $@.tmp \
	  && rm -rf $$d && mv $@.tmp $@

fuzz: deps
	@./tools/ensure_deps.sh $(FUZZ_PACKAGES)
	@nice -n 19 validation/fuzz/run.sh $(FUZZ_SECONDS)

clean:
	rm -rf build build-debug build-asan build-fuzz
