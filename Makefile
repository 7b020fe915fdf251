# make test: the whole set-up on a fresh Debian 12 machine, then every test.
#   1. Debian packages (compiler, Eigen, NLopt, GoogleTest; venv and Python headers for a system
#      Python) when missing
#   2. a virtual environment in .venv with the Python build tools (and, for the tests, the test tools)
#   3. C++ build + ctest (unit tests, the example, the find_package consumer)
#   4. pip install . (the wheel, built by CMake and Ninja with their progress shown) + pytest
# make reproduce needs only steps 1, 2 (build tools) and 4 (the wheel with its plots extra).
SHELL := /bin/bash
PYTHON ?= python3
VENV ?= .venv
BUILD ?= build/cpp
JOBS ?= $(shell nproc)
DEB_PACKAGES := g++ libeigen3-dev libnlopt-cxx-dev libgtest-dev
BUILD_TOOLS := numpy "scikit-build-core>=0.10" "pybind11>=2.12" cmake ninja
TEST_TOOLS := pytest hypothesis matplotlib plotly "dask[distributed]" xarray pyproj scipy netCDF4
# The mission map's browser test loads the page in headless Chromium.
TEST_DEB_PACKAGES := chromium
SUDO := $(shell [ "$$(id -u)" = 0 ] || echo sudo)

.PHONY: test deps venv cpp cpp-test sanitize tsan python python-test docs bench reproduce clean

test: cpp-test python-test

deps:
	@missing=$$(for p in $(DEB_PACKAGES); do dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || echo $$p; done); \
	$(PYTHON) -c 'import venv, ensurepip' 2>/dev/null || missing="$$missing python3-venv"; \
	$(PYTHON) -c 'import sysconfig, os, sys; sys.exit(not os.path.isfile(os.path.join(sysconfig.get_paths()["include"], "Python.h")))' \
	  || missing="$$missing python3-dev"; \
	if [ -n "$$missing" ]; then \
	  echo "installing Debian packages: $$missing"; \
	  $(SUDO) apt-get update -qq && DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq $$missing; \
	fi

$(VENV)/.build-tools: pyproject.toml
	@echo "== creating $(VENV) with the build tools (numpy, scikit-build-core, pybind11, cmake, ninja)"
	$(PYTHON) -m venv $(VENV)
	$(VENV)/bin/python -m pip install --progress-bar off --upgrade pip
	$(VENV)/bin/python -m pip install --progress-bar off $(BUILD_TOOLS)
	touch $@

$(VENV)/.test-tools: $(VENV)/.build-tools
	@missing=$$(for p in $(TEST_DEB_PACKAGES); do dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  echo "== installing Debian packages for the tests: $$missing"; \
	  $(SUDO) apt-get update -qq && DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq $$missing; \
	fi
	@echo "== installing the test tools (pytest, hypothesis, matplotlib, plotly, dask, xarray, pyproj, scipy, netCDF4)"
	$(VENV)/bin/python -m pip install --progress-bar off $(TEST_TOOLS)
	touch $@

venv: $(VENV)/.build-tools

cpp: deps venv
	$(VENV)/bin/cmake -S . -B $(BUILD) -G Ninja -DCMAKE_MAKE_PROGRAM=$(abspath $(VENV))/bin/ninja -DAUVPLAN_BUILD_TESTS=ON
	$(VENV)/bin/cmake --build $(BUILD) -j $(JOBS)

cpp-test: cpp
	cd $(BUILD) && PATH=$(abspath $(VENV))/bin:$$PATH ctest -j $(JOBS) --output-on-failure

# The C++ tests built with AddressSanitizer and UndefinedBehaviorSanitizer (CI runs it after test).
# The install/find_package tests (and the README's install steps) are left out: they build a
# consumer without the sanitizers.
SANITIZE_BUILD ?= build/sanitize
sanitize: deps venv
	$(VENV)/bin/cmake -S . -B $(SANITIZE_BUILD) -G Ninja -DCMAKE_MAKE_PROGRAM=$(abspath $(VENV))/bin/ninja \
	  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DAUVPLAN_SANITIZE=ON -DAUVPLAN_BUILD_TESTS=ON -DAUVPLAN_BUILD_BENCHMARKS=OFF
	$(VENV)/bin/cmake --build $(SANITIZE_BUILD) -j $(JOBS)
	cd $(SANITIZE_BUILD) && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest -j $(JOBS) --output-on-failure -E '^(cmake_export|readme\.install)'

# The thread test (tests/cpp/test_threads.cpp: eight threads sharing graphs, fields and obstacles)
# built with ThreadSanitizer; any data race fails it (CI runs it after sanitize).
TSAN_BUILD ?= build/tsan
tsan: deps venv
	$(VENV)/bin/cmake -S . -B $(TSAN_BUILD) -G Ninja -DCMAKE_MAKE_PROGRAM=$(abspath $(VENV))/bin/ninja \
	  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DAUVPLAN_SANITIZE_THREAD=ON -DAUVPLAN_BUILD_TESTS=ON \
	  -DAUVPLAN_BUILD_EXAMPLES=OFF -DAUVPLAN_BUILD_BENCHMARKS=OFF
	$(VENV)/bin/cmake --build $(TSAN_BUILD) -j $(JOBS) --target test_threads
	TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 $(TSAN_BUILD)/tests/cpp/test_threads

# The wheel: CMake configures and Ninja compiles the extension ([n/N] lines), about 3 minutes on two
# cores the first time, then installs it with the plots extra (matplotlib) that reproduce draws with.
python: deps venv
	@echo "== building and installing the auvplan wheel (C++ extension: about 3 minutes on 2 cores)"
	PATH=$(abspath $(VENV))/bin:$$PATH $(VENV)/bin/python -m pip install -v --progress-bar off --no-build-isolation ".[plots]"
	@echo "== auvplan installed in $(VENV)"

python-test: python $(VENV)/.test-tools
	$(VENV)/bin/python -m pytest -q

# The API reference and the guides (docs/*.md through MyST, autodoc over the installed package) into
# build/docs/index.html; any warning is an error (CI builds it).
docs: python
	$(VENV)/bin/python -m pip install --progress-bar off ".[docs]"
	$(VENV)/bin/python -m sphinx -W --keep-going -q -b html docs build/docs
	@echo "== the documentation is in build/docs/index.html"

# The paper's experiment with the defaults, into a new time-stamped folder.
reproduce: python
	$(VENV)/bin/auvplan reproduce --out reproduce/$(shell date +%Y%m%d-%H%M%S)

bench: python
	$(VENV)/bin/python -m pip install -q ".[bench]"
	$(VENV)/bin/python benchmarks/optimizers.py
	$(VENV)/bin/python benchmarks/local_paths.py
	$(VENV)/bin/python benchmarks/local_paths.py --obstacles
	$(VENV)/bin/python benchmarks/coastal_mission.py
	$(VENV)/bin/python benchmarks/routes.py
	$(VENV)/bin/python benchmarks/fleet_routes.py
	$(VENV)/bin/python benchmarks/survey_lines.py
	$(VENV)/bin/python benchmarks/missions.py
	$(VENV)/bin/python benchmarks/batch.py
	$(VENV)/bin/python benchmarks/real_forecast.py
	$(VENV)/bin/python benchmarks/fleet_missions.py
	$(VENV)/bin/python benchmarks/currents.py

clean:
	rm -rf build $(VENV)
