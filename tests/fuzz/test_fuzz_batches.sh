#!/usr/bin/env bash
# The fuzz driver's batches (fuzz_main.cpp) against one child per sequence, on the
# test FMU Crash (a step crashes for u > 1e50 and hangs for u < -1e50): both runs must
# find the same crashing and hanging sequences, the batched run must attribute each to
# the sequence itself (replayed alone) and fork far less often.
#
# usage: test_fuzz_batches.sh FLEXFLIGHT_FUZZ CRASH_FMU
set -euo pipefail
fuzz=$1 fmu=$2
n=60
# Under AddressSanitizer (scripts/setup.sh sanitize) the Crash FMU's deliberate SIGSEGV must reach
# the driver as a signal, not as ASan's report and exit code 1.
export ASAN_OPTIONS="${ASAN_OPTIONS:+$ASAN_OPTIONS:}handle_segv=0"
run() {  # the driver exits 1 when it finds a crash or a hang
  local code=0
  "$fuzz" "$fmu" --sequences "$n" --seed 7 --alarm 1 --quiet --batch "$1" > "$2" || code=$?
  [[ $code == 1 ]] || { echo "flexflight-fuzz --batch $1 exited $code, expected 1"; cat "$2"; exit 1; }
}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
run 1 "$tmp/single.txt"
run 40 "$tmp/batch.txt"
found() { grep -E '^sequence [0-9]+ \(seed [0-9]+\): (crash|hang)' "$1" | cut -d' ' -f2,5 | sort; }
found "$tmp/single.txt" > "$tmp/single.found"
found "$tmp/batch.txt" > "$tmp/batch.found"
crashes=$(grep -c crash: "$tmp/single.found" || true)
hangs=$(grep -c hang "$tmp/single.found" || true)
echo "one child per sequence: $crashes crashes, $hangs hangs"
echo "batches of 40:"
cat "$tmp/batch.txt"
[[ $crashes -ge 1 && $hangs -ge 1 ]] || { echo "FAIL: expected crashes and hangs"; exit 1; }
diff "$tmp/single.found" "$tmp/batch.found" ||
  { echo "FAIL: the batched run blames other sequences"; exit 1; }
own=$(grep -c "(the sequence's own)" "$tmp/batch.txt" || true)
[[ $own == $((crashes + hangs)) ]] ||
  { echo "FAIL: $own of $((crashes + hangs)) reproduced alone"; exit 1; }
# Every sequence accounted for: completed + crashed + hung = n, in both runs.
for f in single batch; do
  completed=$(sed -nE 's/.*: [0-9]+ sequences \(([0-9]+) completed\).*/\1/p' "$tmp/$f.txt")
  [[ $((completed + crashes + hangs)) == "$n" ]] ||
    { echo "FAIL ($f): $completed completed + $crashes + $hangs != $n"; exit 1; }
done
forks=$(sed -nE 's/.* ([0-9]+) forks.*/\1/p' "$tmp/batch.txt")
# 2 batches, then per crash or hang one replay and one child for the rest of its batch.
[[ $forks -le $((2 + 2 * (crashes + hangs))) ]] || { echo "FAIL: $forks forks"; exit 1; }
echo "PASS: the same $((crashes + hangs)) sequences, each reproduced alone; $forks forks for $n"
