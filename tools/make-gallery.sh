#!/bin/sh
# Remakes the pictures of docs/gallery.md (docs/gallery/) with fdcrun.
# Run from the top of the source tree after building:
#   tools/make-gallery.sh            (uses build/fdcrun, or $FDCRUN)
set -eu
fdcrun=${FDCRUN:-build/fdcrun}
out=docs/gallery
mkdir -p "$out"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# The elevator step's standard panels, straight after the run.
"$fdcrun" diagrams/examples/elevator_step.xml --quiet -o "$tmp/step.csv" \
  --plot "$out/elevator_step.png"

# The pole map at FDC 1.4's level trim (35 m/s, 2000 ft).
"$fdcrun" trim diagrams/beaver.xml --V 35 --H 609.6 --free de,da,dr,pz \
  -o "$tmp/beaver_trim.xml" >/dev/null
"$fdcrun" lin diagrams/beaver.xml --init "$tmp/beaver_trim.xml" \
  --plot "$out/beaver_poles.png" >/dev/null

# The Beaver: Level 1 with its Level 2 groups closed, then opened.
"$fdcrun" draw diagrams/beaver.xml --depth 1 -o "$out/beaver_level1.svg" >/dev/null
"$fdcrun" draw diagrams/beaver.xml --depth 2 -o "$out/beaver_level2.svg" >/dev/null
ls -l "$out"
