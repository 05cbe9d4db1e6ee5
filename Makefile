# SPDX-License-Identifier: MIT
# Entry points for a fresh Debian 12 machine: `make demo` and `make test`.
PRESET ?= release
BUILD_DIR := $(if $(filter release,$(PRESET)),build,build-$(PRESET))

.PHONY: deps build demo test bench package package-check fuzz sanitize clean

deps:
	@scripts/install-deps.sh

build: deps
	cmake --preset $(PRESET)
	cmake --build --preset $(PRESET)

demo: build
	$(BUILD_DIR)/apps/attcal/attcal demo --out $(BUILD_DIR)/demo-out

test: build
	ctest --preset $(PRESET)

# Debian packages attcal and attcal-dev in $(BUILD_DIR)/ (CPack).
package: build
	cd $(BUILD_DIR) && cpack

# Installs the packages with apt-get, runs the installed demo, removes them (CI; needs root or sudo).
package-check: build
	scripts/check-package.sh $(BUILD_DIR)

bench: build
	bench/run.sh $(BUILD_DIR)

# attcal run on a simulated 24 h trial and on 2 h of it against the NumPy peer (bench/README.md);
# the trials (700 MB) are simulated into $(BUILD_DIR)/bench-data once.
.PHONY: bench-e2e
bench-e2e: build
	bench/e2e.sh $(BUILD_DIR)

# The whole test suite built with clang, AddressSanitizer and UBSan, in the fuzz targets' build
# (build-fuzz/: the libraries instrumented once for both).
sanitize: deps
	cmake --preset fuzz
	cmake --build --preset sanitize
	ctest --preset sanitize

# Every libFuzzer target for FUZZ_SECONDS, FUZZ_JOBS at a time (fuzz/README.md; clang, build-fuzz/).
FUZZ_SECONDS ?= 60
FUZZ_JOBS ?= 1
FUZZ_SEED ?= 0
fuzz: deps
	FUZZ_JOBS=$(FUZZ_JOBS) FUZZ_SEED=$(FUZZ_SEED) fuzz/run.sh $(FUZZ_SECONDS)

clean:
	rm -rf build build-debug build-fuzz
