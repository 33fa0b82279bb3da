# The two commands of the README: `make demo` and `make test`. Both install
# what is missing first (scripts/install-deps.sh: Debian packages and .venv/
# with the pinned Python packages, MuJoCo's wheel among them).
BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=

.PHONY: all deps configure build python demo test check bench bench-sweep lint clean

all: build

deps:
	@scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS) >/dev/null

build: configure
	@cmake --build $(BUILD) -j$(JOBS)

# The Python package (pyproject.toml) into .venv/, built in the same build
# folder: pip's build then only links the extension module and installs.
python: build
	@MAKEFLAGS= CMAKE_GENERATOR="Unix Makefiles" .venv/bin/pip install -q --no-deps \
	  --no-build-isolation --disable-pip-version-check -Cbuild-dir=$(BUILD) .

demo: python
	@scripts/demo.sh $(BUILD)

# The README's test command: the release build that `make demo` uses and
# every test on it (C++ and Python). `make check` adds the quality gates:
# the sanitizer build with every test under it, the fuzzers and the lint
# (docs/quality.md).
test: python
	@ctest --test-dir $(BUILD) --output-on-failure -j$(JOBS)

check: asan fuzz lint

bench: python
	@$(BUILD)/bin/finwing bench
	@.venv/bin/python scripts/bench_env.py

# The gait sweep's benchmark (minutes): wall time, gaits per second and the
# speed-up at 2 threads against 1 (scripts/bench_sweep.sh).
bench-sweep: build
	@scripts/bench_sweep.sh $(BUILD)

clean:
	rm -rf $(BUILD) build-asan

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


lint: python
	@scripts/lint.sh

format:
	@git ls-files '*.cc' '*.h' | grep -E '^(plugins|runner|tests|render|assets|models|python)/' | xargs clang-format-14 -i
	@git ls-files '*.py' | xargs .venv/bin/ruff format -q
