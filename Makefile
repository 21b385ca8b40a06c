# LightLab's two-command quick start (README.md): `make run`, `make test`.
# Both install missing Debian packages first (scripts/install-deps.sh).
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=RelWithDebInfo
# WERROR=1: compiler warnings are errors (CMakeLists.txt LIGHTLAB_WERROR;
# .ci/run sets it). Like CMAKE_FLAGS it takes effect when a build folder is
# configured.
WERROR ?= 0
WERROR_FLAG = $(if $(filter 1,$(WERROR)),-DLIGHTLAB_WERROR=ON,)

.PHONY: all deps configure build run test test-asan fuzz bench figures corpus-check fresh-clone-test web web-serve web-dist test-web clean

all: build

deps:
	@./scripts/install-deps.sh

$(BUILD)/CMakeCache.txt: | deps
	cmake -S . -B $(BUILD) $(CMAKE_FLAGS) $(WERROR_FLAG)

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

# The whole suite under AddressSanitizer + UndefinedBehaviorSanitizer
# (LeakSanitizer on), in its own build folder. tests/lsan.supp silences
# leaks inside Mesa and LLVM only (docs/files.md).
# intercept_tls_get_addr=0: up to GCC 13 the runtime's __tls_get_addr
# interceptor takes a dynamic TLS block whose address is 16 past a page
# boundary for a pre-2.25 glibc one and reads a bogus range from the two
# words before it; LeakSanitizer's tracer then dies scanning it at exit
# ("Tracer caught signal 11" after a passing test). Which test it hits
# depends on where malloc puts libLLVM's TLS blocks, so it moves with
# unrelated changes (google/sanitizers#1322). Without the interceptor those blocks are still
# scanned as the dynamic linker's allocations.
# The contexts are torn down fully at exit, joining Mesa's threads, with
# the driver pinned (src/platform/driver_pin.hpp). Mesa's shader disk cache
# stays off for the GL and CLI tests (the window tests keep it: without it
# the background-load test is too slow under ASan). A failed test gets a
# second run; a real leak or error fails both.
ASAN_BUILD ?= build-asan
ASAN_ENV = ASAN_OPTIONS=detect_leaks=1:intercept_tls_get_addr=0:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1 \
	LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp:print_suppressions=0 \
	UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
test-asan: deps
	cmake -S . -B $(ASAN_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLIGHTLAB_SANITIZE=ON $(WERROR_FLAG)
	cmake --build $(ASAN_BUILD) -j$(JOBS)
	$(ASAN_ENV) MESA_SHADER_CACHE_DISABLE=true \
	ctest --test-dir $(ASAN_BUILD) --output-on-failure -j$(JOBS) --repeat until-pass:2 -R '^(gl|cli)\.'
	$(ASAN_ENV) ctest --test-dir $(ASAN_BUILD) --output-on-failure -j$(JOBS) --repeat until-pass:2 -E '^(gl|cli)\.'

# libFuzzer targets (clang), each run for FUZZ_SECONDS from the seed corpus
# in tests/fuzz/corpus/ (copied, so the repository's seeds stay as they are).
FUZZ_BUILD ?= build-fuzz
FUZZ_SECONDS ?= 60
fuzz: deps
	CC=clang CXX=clang++ cmake -S . -B $(FUZZ_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DLIGHTLAB_FUZZ=ON $(WERROR_FLAG)
	cmake --build $(FUZZ_BUILD) -j$(JOBS) --target fuzz_scene_file fuzz_model_import fuzz_model_memory fuzz_texture_decode
	./scripts/run-fuzz.sh $(FUZZ_BUILD) $(FUZZ_SECONDS)

# Every model file of assimp's own test corpus (Debian's assimp-testmodels:
# real and deliberately broken files in about 40 formats) through the
# binary: rendered, or refused with one line, each in under 10 s
# (scripts/model-corpus-check.sh; docs/files.md).
corpus-check: build
	@./scripts/install-deps.sh assimp-testmodels
	./scripts/model-corpus-check.sh $(BUILD)/lightlab

# Every picture under docs/figures/ made anew by the program itself
# (scripts/make-figures.sh; ctest lint.figures checks they are current).
figures: build
	./scripts/make-figures.sh $(BUILD)

# A new user's run: the current commit cloned into an empty folder with no
# ../shared beside it, then `make test` there (scripts/fresh-clone-test.sh).
fresh-clone-test:
	./scripts/fresh-clone-test.sh $(JOBS)

# LightLab in the browser (docs/web.md): the same sources compiled to
# WebAssembly by Debian's emscripten into $(WEB_BUILD)/ (index.html, .js,
# .wasm, .data, page.js, and the exercise's editor.js, CodeMirror bundled
# from npm by scripts/web-editor.sh): a static folder any web server can serve. web-deps.sh
# installs emscripten and Chromium and fetches the SDL2 and ImGui sources
# (Debian source packages) when missing. emscripten's tools need Debian's
# node modules on NODE_PATH.
WEB_BUILD ?= build-web
WEB_PORT ?= 8000
WEB_ENV = NODE_PATH=/usr/share/nodejs
web:
	@./scripts/web-deps.sh $(WEB_BUILD)/deps
	$(WEB_ENV) emcmake cmake -S web -B $(WEB_BUILD) -DLIGHTLAB_WEB_DEPS=$(CURDIR)/$(WEB_BUILD)/deps $(WERROR_FLAG) >/dev/null
	$(WEB_ENV) cmake --build $(WEB_BUILD) -j$(JOBS)
	./scripts/web-editor.sh $(WEB_BUILD)
	@ls -l $(WEB_BUILD)/index.html $(WEB_BUILD)/index.js $(WEB_BUILD)/index.wasm $(WEB_BUILD)/index.data $(WEB_BUILD)/page.js $(WEB_BUILD)/editor.js

# The folder a teacher copies to a static host, and its zip:
# $(WEB_BUILD)/dist/lightlab-web/ (the page, course.html, an example
# course/ folder) and $(WEB_BUILD)/dist/lightlab-web.zip (docs/web.md).
web-dist: web
	./scripts/web-dist.sh $(WEB_BUILD) $(WEB_BUILD)/dist

# Serves $(WEB_BUILD)/ on 127.0.0.1 (Ctrl+C stops it).
web-serve: web
	@echo "LightLab in the browser: http://127.0.0.1:$(WEB_PORT)/index.html"
	python3 -m http.server $(WEB_PORT) --bind 127.0.0.1 --directory $(WEB_BUILD)

# The browser tests (tests/web/): headless Chromium on the web build,
# checked against the native program's images; results and images in
# $(WEB_BUILD)/test-out/.
test-web: build web
	./tests/web/browser_tests.sh $(BUILD)/lightlab $(WEB_BUILD) $(WEB_BUILD)/test-out

clean:
	rm -rf $(BUILD) $(ASAN_BUILD) $(FUZZ_BUILD) $(WEB_BUILD)
