# `make run` and `make test` are the two commands; both set up what is missing first.
BUILD_DIR ?= build
BUILD_TYPE ?= Release
JOBS ?= 2

.PHONY: all setup configure build test run bench clean

all: build

setup:
	@scripts/setup.sh

configure: setup
	@cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) >/dev/null

build: configure
	@cmake --build $(BUILD_DIR) -j$(JOBS)

test: build
	@cd $(BUILD_DIR) && ctest --output-on-failure -j$(JOBS)

# Starts the editor on loopback and prints its address; PORT=0 picks a free port.
PORT ?= 8080
run: build
	@$(BUILD_DIR)/bin/setplay serve --port $(PORT)

bench: build
	@scripts/bench.sh

clean:
	rm -rf $(BUILD_DIR)
