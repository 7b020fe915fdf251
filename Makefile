# make test: the whole set-up on a fresh Debian 12 machine, then every test.
#   1. Debian packages (compiler, Eigen, NLopt, GoogleTest; venv and Python headers for a system
#      Python) when missing
#   2. a virtual environment in .venv with the Python build and test tools
#   3. C++ build + ctest (unit tests, the example, the find_package consumer)
#   4. pip install . (the wheel) + pytest
SHELL := /bin/bash
PYTHON ?= python3
VENV ?= .venv
BUILD ?= build/cpp
JOBS ?= $(shell nproc)
DEB_PACKAGES := g++ libeigen3-dev libnlopt-cxx-dev libgtest-dev
PY_TOOLS := numpy pytest hypothesis matplotlib "dask[distributed]" xarray pyproj scipy netCDF4 "scikit-build-core>=0.10" "pybind11>=2.12" cmake ninja
SUDO := $(shell [ "$$(id -u)" = 0 ] || echo sudo)

.PHONY: test deps venv cpp cpp-test sanitize tsan python python-test bench reproduce clean

test: cpp-test python-test

deps:
	@missing=$$(for p in $(DEB_PACKAGES); do dpkg -s $$p >/dev/null 2>&1 || echo $$p; done); \
	$(PYTHON) -c 'import venv, ensurepip' 2>/dev/null || missing="$$missing python3-venv"; \
	$(PYTHON) -c 'import sysconfig, os, sys; sys.exit(not os.path.isfile(os.path.join(sysconfig.get_paths()["include"], "Python.h")))' \
	  || missing="$$missing python3-dev"; \
	if [ -n "$$missing" ]; then \
	  echo "installing Debian packages: $$missing"; \
	  $(SUDO) apt-get update -qq && DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq $$missing; \
	fi

$(VENV)/.tools: pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(VENV)/bin/python -m pip install -q --upgrade pip
	$(VENV)/bin/python -m pip install -q $(PY_TOOLS)
	touch $@

venv: $(VENV)/.tools

cpp: deps venv
	$(VENV)/bin/cmake -S . -B $(BUILD) -G Ninja -DCMAKE_MAKE_PROGRAM=$(abspath $(VENV))/bin/ninja -DAUVPLAN_BUILD_TESTS=ON
	$(VENV)/bin/cmake --build $(BUILD) -j $(JOBS)

cpp-test: cpp
	cd $(BUILD) && PATH=$(abspath $(VENV))/bin:$$PATH ctest -j $(JOBS) --output-on-failure

# The C++ tests built with AddressSanitizer and UndefinedBehaviorSanitizer (CI runs it after test).
# The install/find_package tests are left out: they build a consumer without the sanitizers.
SANITIZE_BUILD ?= build/sanitize
sanitize: deps venv
	$(VENV)/bin/cmake -S . -B $(SANITIZE_BUILD) -G Ninja -DCMAKE_MAKE_PROGRAM=$(abspath $(VENV))/bin/ninja \
	  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DAUVPLAN_SANITIZE=ON -DAUVPLAN_BUILD_TESTS=ON -DAUVPLAN_BUILD_BENCHMARKS=OFF
	$(VENV)/bin/cmake --build $(SANITIZE_BUILD) -j $(JOBS)
	cd $(SANITIZE_BUILD) && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  ctest -j $(JOBS) --output-on-failure -E '^cmake_export'

# The thread test (tests/cpp/test_threads.cpp: eight threads sharing graphs, fields and obstacles)
# built with ThreadSanitizer; any data race fails it (CI runs it after sanitize).
TSAN_BUILD ?= build/tsan
tsan: deps venv
	$(VENV)/bin/cmake -S . -B $(TSAN_BUILD) -G Ninja -DCMAKE_MAKE_PROGRAM=$(abspath $(VENV))/bin/ninja \
	  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DAUVPLAN_SANITIZE_THREAD=ON -DAUVPLAN_BUILD_TESTS=ON \
	  -DAUVPLAN_BUILD_EXAMPLES=OFF -DAUVPLAN_BUILD_BENCHMARKS=OFF
	$(VENV)/bin/cmake --build $(TSAN_BUILD) -j $(JOBS) --target test_threads
	TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 $(TSAN_BUILD)/tests/cpp/test_threads

python: deps venv
	PATH=$(abspath $(VENV))/bin:$$PATH $(VENV)/bin/python -m pip install -q --no-build-isolation .

python-test: python
	$(VENV)/bin/python -m pytest -q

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
	$(VENV)/bin/python benchmarks/survey_lines.py
	$(VENV)/bin/python benchmarks/missions.py
	$(VENV)/bin/python benchmarks/currents.py

clean:
	rm -rf build $(VENV)
