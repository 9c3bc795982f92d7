# Two commands do all the set-up on a fresh Debian 12 machine: `make demo` and `make test`.
DEB_PACKAGES := build-essential cmake pkg-config git libcli11-dev libtomlplusplus-dev nlohmann-json3-dev \
                libfmt-dev libgtest-dev libgmock-dev libbenchmark-dev libsqlite3-dev sqlite3 libopenmpi-dev openmpi-bin \
                python3 python3-numpy python3-matplotlib \
                libxxhash-dev zlib1g-dev python3-xxhash python3-vtk9 python3-dev pybind11-dev python3-pandas python3-pytest \
                python3-gsd xvfb xauth util-linux chromium
# The report's 3-D view (web/, bundled into python/dustagg/report/web/dist): three.js, esbuild (bundles it into one script
# that works from file://) and playwright-core (the browser test drives Debian's chromium), from npm.
WEB := web
VIEWER_BUNDLE := python/dustagg/report/web/dist/dustagg-viewer.js
# Only for the validation tests (`make validation`): a one-node Slurm cluster (tests/validation/slurm_cluster.sh),
# and ParaView's pvbatch (tests/validation/paraview_frames.sh), 440 MB with its Qt and codecs, which
# `make test` does not need. Its Python modules (python3-paraview) conflict with python3-vtk9 (both ship
# vtkmodules), so they are unpacked into build/paraview-python, which the test puts on PYTHONPATH,
# instead of installed over python3-vtk9.
VALIDATION_PACKAGES := slurm-wlm munge paraview xvfb xauth
PARAVIEW_PYTHON := build/paraview-python
# Only for the coverage-guided fuzzing of the readers (`make fuzz`), not for `make test`.
FUZZ_PACKAGES := clang libclang-rt-14-dev libomp-dev
FUZZ_SECONDS ?= 600
BIN := build/bin/dustagg
JOBS ?= 2

.PHONY: all deps configure build demo test bench validation fuzz sanitize reference clean

all: build

deps: $(VIEWER_BUNDLE)
	@./tools/ensure_deps.sh $(DEB_PACKAGES)

$(VIEWER_BUNDLE): $(WEB)/package-lock.json $(WEB)/src/viewer.js
	@command -v npm >/dev/null || ./tools/ensure_deps.sh nodejs npm
	@cd $(WEB) && npm ci --no-audit --no-fund --loglevel=error && npm run --silent build >/dev/null


configure: deps
	@cmake --preset release >/dev/null

build: configure
	@cmake --build --preset release -j $(JOBS)

# The demo needs the program alone (its report runs python/report.py from the source tree), not the
# test binaries that `build` compiles too.
demo: configure
	@cmake --build --preset release -j $(JOBS) --target dustagg
	@./tools/demo.sh

# The generated reference pages (docs/reference/), rewritten from the code's own tables;
# tests/cli/help_reference.sh fails when the committed ones differ.
reference: configure
	@cmake --build --preset release -j $(JOBS) --target dustagg
	@$(BIN) help --markdown commands >docs/reference/commands.md
	@$(BIN) help --markdown study-keys >docs/reference/study-keys.md

test: build
	@ctest --preset release -j $(JOBS)

bench: build
	@$(BIN) bench --threads 2

validation: build $(PARAVIEW_PYTHON)
	@./tools/ensure_deps.sh $(VALIDATION_PACKAGES)
	@ctest --test-dir build -L validation --output-on-failure

$(PARAVIEW_PYTHON):
	@./tools/ensure_deps.sh $(VALIDATION_PACKAGES)
	@d=$$(mktemp -d) && chmod 755 $$d && (cd $$d && apt-get download -qq python3-paraview) && dpkg-deb -x $$d/python3-paraview_*.deb $@.tmp \
	  && rm -rf $$d && mv $@.tmp $@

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
