# Two commands do all of the setup on a fresh machine: `make run` and `make test`.
BUILD_DIR ?= build
BUILD_TYPE ?= Release
JOBS ?= 2
HOST ?= 127.0.0.1
PORT ?= 8080
DATA_DIR ?= ./data

SAN_BUILD_DIR ?= build-sanitize
FUZZ_BUILD_DIR ?= build-fuzz
FUZZ_SECONDS ?= 60
FUZZERS = fuzz_api fuzz_document fuzz_polygon_sum fuzz_polytope_sum fuzz_readers

.PHONY: all deps configure build check-noop-build run test test-sanitize fuzz bench format clean

all: build

deps:
	@scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=$(BUILD_TYPE) >/dev/null

build: configure
	@cmake --build $(BUILD_DIR) -j $(JOBS)

# A second build with nothing changed must compile and link nothing (issue 10:
# the embedded page used to be rewritten at every configure and relink 30 targets).
check-noop-build: build
	@out=$$(cmake --build $(BUILD_DIR) -j $(JOBS) 2>&1 | grep -E 'Building|Linking' || true); \
	  if [ -n "$$out" ]; then echo "a no-op build rebuilt:"; echo "$$out"; exit 1; fi; \
	  echo "no-op build: nothing rebuilt"

run: build
	$(BUILD_DIR)/bin/cspace-server --host $(HOST) --port $(PORT) --data-dir $(DATA_DIR)

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

# The suite again with AddressSanitizer + UndefinedBehaviorSanitizer (CI runs
# it after `make test`); the slowest CGAL comparisons are left to `make test`.
test-sanitize: deps
	@cmake -S . -B $(SAN_BUILD_DIR) -DCMAKE_BUILD_TYPE=Release -DCSPACE_SANITIZE=ON \
	  -DCSPACE_BUILD_BENCH=OFF >/dev/null
	@cmake --build $(SAN_BUILD_DIR) -j $(JOBS)
	cd $(SAN_BUILD_DIR) && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
	  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  ctest --output-on-failure -j $(JOBS) -E 'HundredThousandVertices|TenThousand'

# Builds the libFuzzer targets with clang-15 (ASan + UBSan) and runs each for
# FUZZ_SECONDS on its seed corpus in tests/fuzz/corpus/; new inputs go to
# $(FUZZ_BUILD_DIR)/corpus, crashes to $(FUZZ_BUILD_DIR)/crashes.
fuzz:
	@scripts/install-deps.sh fuzz
	@cmake -S . -B $(FUZZ_BUILD_DIR) -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++-15 \
	  -DCSPACE_FUZZ=ON -DCSPACE_WERROR=OFF -DCSPACE_BUILD_TESTS=OFF -DCSPACE_BUILD_BENCH=OFF >/dev/null
	@cmake --build $(FUZZ_BUILD_DIR) -j $(JOBS)
	@mkdir -p $(FUZZ_BUILD_DIR)/crashes
	@for f in $(FUZZERS); do \
	  mkdir -p $(FUZZ_BUILD_DIR)/corpus/$$f; \
	  echo "fuzz: $$f for $(FUZZ_SECONDS) s"; \
	  $(FUZZ_BUILD_DIR)/bin/$$f -max_total_time=$(FUZZ_SECONDS) -rss_limit_mb=4096 -timeout=30 \
	    -print_final_stats=1 -artifact_prefix=$(FUZZ_BUILD_DIR)/crashes/$$f- \
	    $(FUZZ_BUILD_DIR)/corpus/$$f tests/fuzz/corpus/$$f || exit 1; \
	done

bench: build
	$(BUILD_DIR)/bin/cspace-bench all

format:
	clang-format -i $$(git ls-files '*.cpp' '*.h')

clean:
	rm -rf $(BUILD_DIR)
