# ftaudit: the whole set-up is `make report` or `make test` on Debian 12.
PRESET ?= release
BUILD  ?= build
JOBS   ?= 2
QUICK  ?=

.PHONY: all deps configure build test asan tsan fuzz report bench clean
all: build

deps:
	@bash scripts/deps.sh

configure: deps
	@cmake --preset $(PRESET) >/dev/null

build: configure
	@cmake --build --preset $(PRESET) -j $(JOBS)

# Every test through CTest; JUnit XML in $(BUILD)/junit.xml.
test: build
	@ctest --preset $(PRESET) --output-junit junit.xml

# Sanitizer build (clang-14, ASan + UBSan; build-asan/) and its tests (labels slow, report,
# cluster, rlimit and certify-docs excluded); the same tree holds the libFuzzer targets of make fuzz.
asan:
	@bash scripts/deps.sh --fuzz
	@$(MAKE) --no-print-directory test PRESET=asan BUILD=build-asan

# ThreadSanitizer on the tests that run two threads (RunOptions::threads, SpscRing,
# WorkerThread); the last stage of CI (.ci/run).
tsan: deps
	@cmake --preset tsan >/dev/null
	@cmake --build --preset tsan
	@ctest --preset tsan

# libFuzzer targets of tests/fuzz (clang-14, ASan + UBSan; the asan preset's tree build-asan/),
# FUZZ_SECONDS each (docs/reliability.md "Fuzzing"); non-zero exit on any finding. CI runs it
# after make asan with FUZZ_SECONDS=10 (.ci/run).
FUZZ_SECONDS ?= 30
fuzz:
	@bash scripts/deps.sh --fuzz
	@bash scripts/fuzz.sh $(FUZZ_SECONDS)

# The full audit on the paper's defaults; outputs under report/.
report: build
	@bash scripts/report.sh $(QUICK)

bench: build
	@bash scripts/bench.sh

clean:
	rm -rf build build-debug build-asan build-tsan report
