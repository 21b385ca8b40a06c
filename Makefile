# LightLab's two-command quick start (README.md): `make run`, `make test`.
# Both install missing Debian packages first (scripts/install-deps.sh).
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=RelWithDebInfo

.PHONY: all deps configure build run test bench clean

all: build

deps:
	@./scripts/install-deps.sh

$(BUILD)/CMakeCache.txt: | deps
	cmake -S . -B $(BUILD) $(CMAKE_FLAGS)

configure: $(BUILD)/CMakeCache.txt

build: deps configure
	cmake --build $(BUILD) -j$(JOBS)

# The window on a display; without one, the default scene's comparison
# table as a PNG (path printed).
run: build
	@./scripts/run-default.sh $(BUILD)/lightlab

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j$(JOBS)

# LightLab against its floor (bench/baseline.cpp) and the performance
# targets; results in $(BUILD)/bench/, the plot in docs/performance.png
# (docs/performance.md).
bench: build
	cmake --build $(BUILD) -j$(JOBS) --target lightlab_baseline load_bench bench_plot cpu_bench
	@./bench/run.sh $(BUILD)

clean:
	rm -rf $(BUILD)
