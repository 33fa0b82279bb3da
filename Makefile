# The two commands of the README: `make demo` and `make test`. Both install
# the missing Debian packages first (scripts/install-deps.sh).
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=

.PHONY: all deps configure build demo test test-release bench lint clean

all: build

deps:
	@scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS) >/dev/null

build: configure
	@cmake --build $(BUILD) -j$(JOBS)

demo: build
	@scripts/demo.sh $(BUILD)

# The README's test command: the sanitizer build (clang-14, ASan + UBSan,
# preset 'asan' in build-asan), every test under it, then every fuzz target
# for FUZZ_SECONDS (docs/quality.md). `make test-release` runs the tests on
# the release build that `make demo` uses.
test: asan fuzz

test-release: build
	@ctest --test-dir $(BUILD) --output-on-failure -j$(JOBS)

bench: build
	@$(BUILD)/bin/finwing bench

clean:
	rm -rf $(BUILD)

# Quality gates (docs/quality.md): the sanitizer build and every test under
# it; the fuzzers for FUZZ_SECONDS each, two at a time.
FUZZ_SECONDS ?= 30

.PHONY: asan-build asan fuzz format

asan-build: deps
	@cmake --preset asan >/dev/null
	@cmake --build --preset asan -j$(JOBS)

asan: asan-build
	@ctest --preset asan -j$(JOBS)

fuzz: asan-build
	@tests/fuzz/run_fuzzers.sh build-asan $(FUZZ_SECONDS)


lint: deps
	@scripts/lint.sh

format:
	@git ls-files '*.cc' '*.h' | grep -E '^(plugins|runner|tests|render|assets|models)/' | xargs clang-format-14 -i
