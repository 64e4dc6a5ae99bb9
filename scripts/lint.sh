#!/usr/bin/env bash
# The house-style check (CONTRIBUTING.md) on the whole tree, run by `scripts/setup.sh lint`:
#   1. clang-format (.clang-format) on every tracked C/C++ source and header;
#   2. clang-tidy's readability-identifier-naming, configured in .clang-tidy to the house style, on
#      every translation unit of the project in the build's compile_commands.json, and through them
#      on the project's headers. (.clang-tidy also enables bug-prone, analyzer and performance checks
#      for editors and reviews; they are not part of this gate: 43 findings of theirs are open.)
# Exits 1 with the offending files or diagnostics listed, 0 when the tree is clean.
#
#   scripts/lint.sh BUILD_DIR [JOBS]
set -euo pipefail

build="${1:?usage: lint.sh BUILD_DIR [JOBS]}"
jobs="${2:-$(nproc)}"
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

if [ ! -f "$build/compile_commands.json" ]; then
  echo "lint: $build/compile_commands.json is missing (configure the build first)" >&2
  exit 2
fi

status=0
mapfile -t sources < <(git ls-files '*.cpp' '*.hpp' '*.h' '*.cc')
echo "lint: clang-format on ${#sources[@]} files"
unformatted=()
for f in "${sources[@]}"; do
  clang-format --dry-run -Werror "$f" >/dev/null 2>&1 || unformatted+=("$f")
done
if [ ${#unformatted[@]} -gt 0 ]; then
  echo "lint: not clang-formatted (clang-format -i FILE):" >&2
  printf '  %s\n' "${unformatted[@]}" >&2
  status=1
fi

# The project's own translation units only (not generated files in the build folder).
tus="^$root/(modeldesc|fmu_rigidbody|fmu_modal|fmu_flow|master|tests|bench|examples)/"
echo "lint: clang-tidy on the project's translation units ($jobs jobs)"
log="$build/lint-clang-tidy.log"
# Compiler warnings are GCC's job (the build, -Werror); clang-tidy reports its own checks only.
run-clang-tidy -p "$build" -j "$jobs" -quiet -checks="-*,readability-identifier-naming" \
  -extra-arg=-w "$tus" \
  >"$log" 2>&1 || true
# A diagnostic line is "file:line:col: warning|error: ..."; keep one of each (headers repeat).
# The analyzer may end a path in a system header (Ipopt's SmartPtr): only the project's files count.
diagnostics=$(sed 's/\x1b\[[0-9;]*m//g' "$log" | grep -E "^$root/[^:]+:[0-9]+:[0-9]+: (warning|error):" |
  grep -v "^$root/build" | sort -u || true)
if [ -n "$diagnostics" ]; then
  echo "lint: clang-tidy reports $(wc -l <<<"$diagnostics") diagnostics (full log: $log):" >&2
  echo "$diagnostics" >&2
  status=1
elif ! grep -q "clang-tidy" "$log"; then
  echo "lint: clang-tidy did not run (see $log)" >&2
  status=1
fi

[ "$status" -eq 0 ] && echo "lint: clean"
exit "$status"
