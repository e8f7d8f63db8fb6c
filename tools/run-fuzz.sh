#!/usr/bin/env bash
# Builds the libFuzzer targets (CMake preset `fuzz`: clang++, ASan + UBSan) and runs each for a
# bounded time on its committed seed corpus (docs/fuzzing.md). Exits non-zero on the first crash,
# leak, sanitizer report, timeout or out-of-memory, leaving the input that caused it in
# build/fuzz/artifacts/. New inputs found go to build/fuzz/corpus/ (not committed).
#   CRATER_FUZZ_SECONDS   time per target (default 60)
#   CRATER_FUZZ_TARGETS   which targets (default "deck sesame")
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${CRATER_FUZZ_SECONDS:-60}"
targets="${CRATER_FUZZ_TARGETS:-deck sesame}"

cmake --preset fuzz
cmake --build --preset fuzz

for t in $targets; do
  work="build/fuzz/corpus/$t"
  artifacts="build/fuzz/artifacts/$t/"
  mkdir -p "$work" "$artifacts"
  echo "== fuzz_$t: ${seconds} s on fuzz/corpus/$t"
  # -timeout: one input taking over 10 s is a hang; -rss_limit_mb also caps single mallocs.
  ./build/fuzz/fuzz/fuzz_"$t" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 \
    -max_len=8192 -print_final_stats=1 -artifact_prefix="$artifacts" "$work" "fuzz/corpus/$t"
done
echo "fuzz: no crash in ${seconds} s per target ($targets)"
