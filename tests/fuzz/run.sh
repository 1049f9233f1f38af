#!/bin/sh
# Runs the fdc fuzz targets, one after the other (one fuzzing process at a
# time: the machine is shared), for SECONDS each.
#
#   tests/fuzz/run.sh [SECONDS] [TARGET...]       targets: diagram value oppoint
#
# Builds build-fuzz with clang (-DFDC_FUZZ=ON) when needed, seeds each
# target from tests/fuzz/collect_corpus.sh, keeps the growing corpus in
# build-fuzz/corpus/TARGET and anything found in build-fuzz/artifacts/TARGET.
# Exit status 1 if a target crashed, leaked or hung: copy the artifact into
# tests/fuzz/regressions/TARGET/, fix the runtime, and the normal build's
# runtime/test_fuzz_regressions replays it from then on.
# FDC_FUZZ_BUILD overrides the build directory; FDC_FUZZ_NOBUILD=1 runs the
# targets as they are built. FDC_FUZZ_TIMEOUT (seconds, default 60) is how long
# one input may run before it counts as a hang: the seeds include diagrams that
# expand to the 100000-instance limit before they are refused, which takes
# about 4 s of CPU under ASan, and longer in wall time on a busy machine.
set -eu
src=$(cd "$(dirname "$0")/../.." && pwd)
seconds=${1:-60}
timeout=${FDC_FUZZ_TIMEOUT:-60}
[ $# -gt 0 ] && shift
targets=${*:-diagram value oppoint}
build=${FDC_FUZZ_BUILD:-$src/build-fuzz}

if [ ! -f "$build/CMakeCache.txt" ]; then
  CC=clang cmake -S "$src" -B "$build" -DFDC_FUZZ=ON -DFDC_WERROR=ON -DFDC_TESTS=OFF \
    -DFDC_BENCH=OFF >/dev/null
fi
[ -n "${FDC_FUZZ_NOBUILD:-}" ] || cmake --build "$build" -j2 >/dev/null

seeds=$(mktemp -d)
trap 'rm -rf "$seeds"' EXIT
"$src/tests/fuzz/collect_corpus.sh" "$seeds"
cp "$src/tests/fuzz/diagram.dict" "$seeds/diagram.dict"
"$build/fdcrun" blocks | while read -r name rest; do printf '"%s"\n' "$name"; done \
  >>"$seeds/diagram.dict"

status=0
for t in $targets; do
  corpus="$build/corpus/$t"
  artifacts="$build/artifacts/$t"
  mkdir -p "$corpus" "$artifacts"
  dict=""
  [ "$t" = diagram ] && dict="-dict=$seeds/diagram.dict"
  echo "== fuzz_$t for ${seconds}s"
  # shellcheck disable=SC2086
  if ! "$build/tests/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout="$timeout" -rss_limit_mb=2048 \
      -max_len=65536 -print_final_stats=1 -artifact_prefix="$artifacts/" $dict \
      "$corpus" "$seeds/$t" 2>"$build/fuzz_$t.log"; then
    status=1
    echo "fuzz_$t found a problem: see $build/fuzz_$t.log and $artifacts/"
  fi
  grep -E '^stat::number_of_executed_units|^Done|^==[0-9]+==ERROR|^SUMMARY' "$build/fuzz_$t.log" || true
done
exit $status
