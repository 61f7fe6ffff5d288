# rdem — the two commands of the quick start:
#   make run    install missing Debian packages, build (Release), run the main example
#               (a radial compaction of 300 hexapods, alpha = 1.5; `make box-example` runs
#               the older example of hexapods poured into a box)
#   make test   install missing Debian packages, build (Release), run the whole test suite
# and for developers:
#   make unit   the fast tests only (ctest -L unit, about a minute)
#   make asan   the asan-ubsan preset: AddressSanitizer + UBSan (clang), its unit tests
#               and every fuzz target for a bounded time (CMakePresets.json)
#   make ci     what CI runs (.ci/run): make test with warnings as errors and make asan, the
#               asan-ubsan build running beside the release tests
BUILD ?= build
JOBS  ?= $(shell nproc)
DEBIAN_PACKAGES = g++ cmake make libeigen3-dev libcli11-dev libtoml11-dev nlohmann-json3-dev \
                  libgtest-dev libbenchmark-dev python3 python3-numpy python3-matplotlib \
                  zlib1g-dev paraview xvfb clang-format pybind11-dev python3-dev python3-pytest \
                  python3-nbclient python3-nbformat python3-ipykernel parallel \
                  libopenmpi-dev openmpi-bin
# The asan-ubsan preset builds with clang (faster to compile with sanitizers than g++) and its
# libFuzzer and OpenMP runtimes.
ASAN_PACKAGES = clang libclang-rt-14-dev libomp-14-dev
BOX_EXAMPLE ?= examples/hexapods_in_a_box/case.toml

CMAKE_FLAGS ?=

.PHONY: deps build run box-example test unit asan ci bench clean

deps:
	@missing=""; for p in $(DEBIAN_PACKAGES) $(EXTRA_PACKAGES); do \
	  dpkg -s $$p >/dev/null 2>&1 || missing="$$missing $$p"; done; \
	if [ -n "$$missing" ]; then \
	  echo "Installing Debian packages:$$missing"; \
	  SUDO=""; [ "$$(id -u)" -ne 0 ] && SUDO=sudo; \
	  $$SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq $$missing; \
	fi

build: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)
	cmake --build $(BUILD) -j $(JOBS)

run: build
	./$(BUILD)/rdem compact --shape hexapod --alpha 1.5 --np 300 --seed 1 --out out/compaction

box-example: build
	./$(BUILD)/rdem run $(BOX_EXAMPLE) --out out/box_example

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS) -LE fuzz

unit: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS) -L unit

asan:
	$(MAKE) deps EXTRA_PACKAGES="$(ASAN_PACKAGES)"
	cmake --preset asan-ubsan
	cmake --build --preset asan-ubsan -j $(JOBS)
	ctest --preset asan-ubsan -j $(JOBS)

# The release tests leave a core idle for most of their longest test (a compaction of 1 000
# plates, about 9 min on one thread): CI builds the asan-ubsan preset beside them.
ci:
	$(MAKE) deps EXTRA_PACKAGES="$(ASAN_PACKAGES)"
	$(MAKE) build CMAKE_FLAGS="-DRDEM_WERROR=ON -DRDEM_BUILD_BENCH=OFF -DRDEM_REQUIRE_PYTHON=ON -DRDEM_REQUIRE_MPI=ON"
	cmake --preset asan-ubsan
	(cmake --build --preset asan-ubsan -j $(JOBS) > build-asan/build.log 2>&1; echo $$? > build-asan/build.rc) & \
	  (cd $(BUILD) && ctest --output-on-failure -j $(JOBS) -LE fuzz); tests=$$?; wait; \
	  tail -n 5 build-asan/build.log; [ "$$(cat build-asan/build.rc)" = 0 ] || { tail -n 60 build-asan/build.log; exit 1; }; \
	  exit $$tests
	ctest --preset asan-ubsan -j $(JOBS)

# Benchmarks run on the native build (BENCHMARKS.md): build-native/, -march=native.
bench: deps
	cmake --preset native
	cmake --build --preset native -j $(JOBS)
	./build-native/bench_step --benchmark_counters_tabular=true

clean:
	rm -rf $(BUILD) build-asan build-debug build-validate build-native
