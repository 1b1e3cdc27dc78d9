# The two commands of the README:
#   make demo   install what is missing, build, open the demo study in davit
#               (without a display: run it through davit-cli into out/)
#   make test   install what is missing, build, run every test with CTest
# Other targets: build, package, bench, fuzz, format, clean.
#   make fuzz               clang + libFuzzer + ASan/UBSan (preset fuzz, build/fuzz): every
#                           reader's fuzz target for FUZZ_SECONDS each (FUZZ_TARGETS to choose)
#   make test PRESET=asan   the whole suite under AddressSanitizer + UBSan (docs/validation.md)

PRESET ?= ci
# ccache (when installed) keys on paths relative to the checkout, so a fresh clone elsewhere
# (CI) reuses what an earlier build compiled.
export CCACHE_BASEDIR := $(CURDIR)
export CCACHE_NOHASHDIR := 1
BUILD_DIR := build/$(PRESET)
JOBS ?= $(shell nproc)
DEMO_STUDY := resources/demo/demo.davit
FUZZ_SECONDS ?= 60
FUZZ_TARGETS ?=
# Sanitizer builds: fatal UBSan reports with a stack, AddressSanitizer's and LeakSanitizer's
# suppressions for system libraries (tests/sanitizers/*.supp); also set per test by CMake, here
# for the CLI tests.
ifeq ($(PRESET),asan)
export UBSAN_OPTIONS ?= print_stacktrace=1:halt_on_error=1
export ASAN_OPTIONS ?= detect_leaks=1:strict_string_checks=1:check_initialization_order=1:suppressions=$(CURDIR)/tests/sanitizers/asan.supp
export LSAN_OPTIONS ?= suppressions=$(CURDIR)/tests/sanitizers/lsan.supp:print_suppressions=0
endif

.PHONY: all deps configure build test demo package bench fuzz format clean

all: build

deps:
	@bash packaging/install-deps.sh

configure: deps
	@if [ ! -f $(BUILD_DIR)/build.ninja ]; then cmake --preset $(PRESET); fi

build: configure
	cmake --build $(BUILD_DIR) -j $(JOBS)

test: build
	ctest --test-dir $(BUILD_DIR) --output-on-failure -j $(JOBS)

demo: build
	@if [ -n "$$DISPLAY" ] || [ -n "$$WAYLAND_DISPLAY" ]; then \
	  echo "demo: opening $(DEMO_STUDY) in davit"; \
	  $(BUILD_DIR)/bin/davit $(DEMO_STUDY); \
	else \
	  echo "demo: no display; running $(DEMO_STUDY) headless through davit-cli into out/"; \
	  bash packaging/run-demo-headless.sh $(BUILD_DIR)/bin/davit-cli $(DEMO_STUDY) out; \
	fi

package: build
	cmake --build $(BUILD_DIR) --target package

bench: build
	@bash tests/benchmarks/run.sh $(BUILD_DIR)

fuzz: deps
	@if [ ! -f build/fuzz/build.ninja ]; then cmake --preset fuzz; fi
	cmake --build build/fuzz --target fuzz_targets -j $(JOBS)
	bash tests/fuzz/run.sh build/fuzz $(FUZZ_SECONDS) $(FUZZ_TARGETS)

format:
	@git ls-files '*.cpp' '*.h' | xargs clang-format -i

clean:
	rm -rf build out
