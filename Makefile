# `make run` and `make test` are the two commands; both set up what is missing first.
BUILD_DIR ?= build
BUILD_TYPE ?= Release
JOBS ?= 2

.PHONY: all setup configure build test test-asan test-rcss test-slurm fuzz run bench clean install record-calibration

all: build

setup:
	@tools/scripts/setup.sh

configure: setup
	@cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) >/dev/null

build: configure
	@cmake --build $(BUILD_DIR) -j$(JOBS)

test: build
	@cd $(BUILD_DIR) && ctest --output-on-failure -j$(JOBS)

# The C++ suite under ASan + UBSan (g++, no recovery), in its own build folder; run by
# .ci/run after `make test`. Everything runs (the browser tests too: 33 s here);
# ASAN_CTEST_ARGS="-LE web" leaves out the ctest label web (docs/testing.md).
ASAN_DIR ?= build-asan
ASAN_CTEST_ARGS ?=
test-asan: setup
	@cmake -S . -B $(ASAN_DIR) -DCMAKE_BUILD_TYPE=Asan -DSETPLAY_SANITIZE=ON >/dev/null
	@cmake --build $(ASAN_DIR) -j$(JOBS)
	@cd $(ASAN_DIR) && ASAN_OPTIONS=detect_leaks=1:check_initialization_order=1:strict_init_order=1 \
	  UBSAN_OPTIONS=print_stacktrace=1 ctest --output-on-failure -j$(JOBS) $(ASAN_CTEST_ARGS)

# Real trials in rcssserver against helios-base (docs/rcss.md): tools/scripts/setup-rcss.sh builds
# rcssserver, librcsc and helios-base once (cached), then a build folder of its own with
# SETPLAY_WITH_RCSS runs the ctest label rcss. Not part of `make test`; .ci/run runs it
# when ../shared/vendor is there.
RCSS_DIR ?= build-rcss
test-rcss: setup
	@prefix="$$(tools/scripts/setup-rcss.sh)" && \
	  cmake -S . -B $(RCSS_DIR) -DCMAKE_BUILD_TYPE=Release -DSETPLAY_WITH_RCSS=ON -DSETPLAY_RCSS_PREFIX="$$prefix" \
	    -DSETPLAY_BUILD_BENCHMARKS=OFF >/dev/null && \
	  cmake --build $(RCSS_DIR) -j$(JOBS) --target rcss_test_programs && \
	  cd $(RCSS_DIR) && ctest -L rcss --output-on-failure

# `setplay eval --shard` on a private single-node Slurm (slurm-wlm and munge, installed when
# missing; run as root): a 4-task array of the thesis corner merged equals one run, byte for
# byte, and so do the Kubernetes job files' commands. Not part of `make test` (docs/cluster.md).
test-slurm: build
	@SETPLAY=$(BUILD_DIR)/bin/setplay tools/scripts/test_slurm.sh

# libFuzzer targets (tests/fuzz/, clang), each run for FUZZ_SECONDS on one core and at most
# FUZZ_RUNS executions when set; not part of `make test`. FUZZ_TARGETS picks some.
FUZZ_DIR ?= build-fuzz
FUZZ_CXX ?= clang++-14
FUZZ_SECONDS ?= 60
FUZZ_RUNS ?=
FUZZ_TARGETS ?= text json scenario preview
fuzz:
	@tools/scripts/setup.sh --fuzz
	@cmake -S . -B $(FUZZ_DIR) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=$(FUZZ_CXX) -DSETPLAY_FUZZ=ON >/dev/null
	@cmake --build $(FUZZ_DIR) --target fuzzers -j$(JOBS)
	@FUZZ_DIR=$(FUZZ_DIR) FUZZ_SECONDS=$(FUZZ_SECONDS) FUZZ_RUNS=$(FUZZ_RUNS) tools/scripts/fuzz.sh $(FUZZ_TARGETS)

# Starts the editor on loopback and prints its address with the token the API needs
# (http://127.0.0.1:PORT/?token=T: open that); PORT=0 picks a free port.
PORT ?= 8080
run: build
	@$(BUILD_DIR)/bin/setplay serve --port $(PORT)

bench: build
	@tools/scripts/bench.sh

# Re-records the real rates the preview is calibrated against (docs/calibration.md): about
# an hour of both cores in rcssserver, after `make test-rcss` has built the stack.
record-calibration:
	@tools/scripts/record-calibration.sh

clean:
	rm -rf $(BUILD_DIR) $(ASAN_DIR) $(FUZZ_DIR) $(RCSS_DIR)

# Installs the program, its web editor, library and docs under PREFIX (relocatable).
PREFIX ?= /usr/local
install: build
	@cmake --install $(BUILD_DIR) --prefix $(PREFIX)
