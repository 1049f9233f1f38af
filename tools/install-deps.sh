#!/bin/sh
# Installs what fdc needs to build and test on Debian 12, from Debian's packages.
set -eu
packages="build-essential cmake pkg-config libxml2-dev libsundials-dev libcmocka-dev liblapacke-dev libmuparser-dev libgsl-dev clang-format valgrind cppcheck libplplot-dev plplot-driver-cairo libgraphviz-dev libmatio-dev libpng-dev python3 python3-numpy python3-scipy python3-pytest poppler-utils octave slurm-wlm munge"
missing=""
for p in $packages; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
[ -z "$missing" ] && exit 0
if [ "$(id -u)" -eq 0 ]; then sudo=""; else sudo="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
# shellcheck disable=SC2086
$sudo apt-get install -y -qq --no-install-recommends $missing
