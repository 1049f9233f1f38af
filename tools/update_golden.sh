#!/bin/sh
# Regenerates the golden outputs in tests/golden/: for every diagram in
# diagrams/ and diagrams/examples/, the time and the first six columns of
# its log at 1 Hz, as `fdcrun DIAGRAM --dt-out 1` writes them. The test
# runtime/test_golden compares each diagram's run with its file at 1e-9
# relative. Run only when a change is meant to change the results (and say
# why in the commit):
#   cmake --build build && tools/update_golden.sh
# FDCRUN names another fdcrun than build/fdcrun.
set -eu
cd "$(dirname "$0")/.."
fdcrun=${FDCRUN:-build/fdcrun}
mkdir -p tests/golden
for d in diagrams/*.xml diagrams/examples/*.xml; do
  out=tests/golden/$(echo "$d" | sed 's|^diagrams/||; s|/|_|g; s|\.xml$|.csv|')
  "$fdcrun" "$d" --dt-out 1 | cut -d, -f1-7 >"$out.tmp"
  mv "$out.tmp" "$out"
  echo "$out"
done
