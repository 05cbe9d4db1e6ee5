# SPDX-License-Identifier: MIT
# Entry points for a fresh Debian 12 machine: `make demo` and `make test`.
PRESET ?= release
BUILD_DIR := $(if $(filter release,$(PRESET)),build,build-$(PRESET))

.PHONY: deps build demo test bench clean

deps:
	@scripts/install-deps.sh

build: deps
	cmake --preset $(PRESET)
	cmake --build --preset $(PRESET)

demo: build
	$(BUILD_DIR)/apps/attcal/attcal demo --out $(BUILD_DIR)/demo-out

test: build
	ctest --preset $(PRESET)

bench: build
	bench/run.sh $(BUILD_DIR)

clean:
	rm -rf build build-debug build-asan
