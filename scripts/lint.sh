#!/usr/bin/env bash
# make lint: clang-format (check only), the layering of the includes,
# clang-tidy (.clang-tidy) and cppcheck
# over the project's own C++ sources; fails on any finding. `make format`
# applies clang-format. LINT_BUILD is the build folder it configures (with
# clang, the fuzz targets included) for the compile commands.
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${LINT_BUILD:-build-lint}
JOBS=${JOBS:-$(nproc)}
# Extra clang-tidy checks, added to .clang-tidy's (CI passes
# -checks=-clang-analyzer-* to stay within its time).
TIDY_CHECKS=${TIDY_CHECKS:-}
DIRS='plugins|runner|tests|render|assets|models|python'

if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  mapfile -t sources < <(git ls-files '*.cc' '*.h' | grep -E "^($DIRS)/")
else
  mapfile -t sources < <(find plugins runner tests render assets models \
    \( -name '*.cc' -o -name '*.h' \) 2>/dev/null | sort)
fi
status=0

echo "lint: clang-format (${#sources[@]} files)"
if ! clang-format-14 --dry-run --Werror "${sources[@]}"; then
  echo "lint: clang-format: run 'make format'"
  status=1
fi

echo "lint: Python (ruff format and check, mypy --strict on the package)"
PY_TYPED=(python/finwing tests/python/test_package.py tests/python/test_tuna_env.py
  scripts/bench_env.py)
mapfile -t py_sources < <(git ls-files '*.py' 2>/dev/null || find . -name '*.py' -not -path './.venv/*' -not -path './build*')
if ! .venv/bin/ruff format --check -q "${py_sources[@]}" ||
   ! .venv/bin/ruff check -q "${PY_TYPED[@]}"; then
  echo "lint: ruff: run 'make format'"
  status=1
fi
# mypy reads the installed package, whose extension stubs the build made.
if ! (cd /tmp && "$OLDPWD/.venv/bin/mypy" --config-file "$OLDPWD/pyproject.toml" -p finwing) ||
   ! .venv/bin/mypy --config-file pyproject.toml "${PY_TYPED[@]:1}"; then
  echo "lint: mypy found problems (the package: make python first)"
  status=1
fi

echo "lint: layering (docs/architecture.md)"
if ! python3 scripts/check_layering.py .; then
  status=1
fi

cmake -S . -B "$BUILD" -DCMAKE_C_COMPILER=clang-14 \
  -DCMAKE_CXX_COMPILER=clang++-14 -DFINWING_FUZZ=ON >/dev/null

echo "lint: clang-tidy"
# Units unchanged since a clean check are skipped (scripts/clang_tidy_cached.py;
# TIDY_CACHE=off checks every one).
tidy_flags=(--jobs "$JOBS")
[ -n "$TIDY_CHECKS" ] && tidy_flags+=(--checks="$TIDY_CHECKS")
[ "${TIDY_CACHE:-on}" = off ] && tidy_flags+=(--no-cache)
if ! scripts/clang_tidy_cached.py "$BUILD" "$PWD" "$PWD/($DIRS)/.*\.cc$" \
    "${tidy_flags[@]}"; then
  echo "lint: clang-tidy found problems"
  status=1
fi

echo "lint: cppcheck"
if ! cppcheck --project="$BUILD/compile_commands.json" --library=googletest \
    --enable=warning,style,performance,portability --std=c++20 -q -j "$JOBS" \
    --inline-suppr --suppressions-list=scripts/cppcheck-suppressions.txt \
    --config-exclude=/usr/include --suppress='*:/usr/include/*' \
    --config-exclude="$PWD/.venv" --suppress="*:$PWD/.venv/*" \
    --template='{file}:{line}: {severity}: {message} [{id}]' \
    --error-exitcode=1; then
  echo "lint: cppcheck found problems"
  status=1
fi

[ $status -eq 0 ] && echo "lint: clean"
exit $status
