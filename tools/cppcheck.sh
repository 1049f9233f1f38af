#!/bin/sh
# Static analysis of runtime/ and blocks/ with cppcheck (Debian's): every
# warning, portability and performance check, the C11 standard, the
# project's include paths. Exits nonzero on any finding not in
# .ci/cppcheck-suppressions.txt (each entry there says why it is false).
# Run by .ci/run and by the ctest test style/cppcheck.
set -eu
cd "$(dirname "$0")/.."
exec cppcheck --enable=warning,portability,performance --std=c11 --inline-suppr \
  --suppressions-list=.ci/cppcheck-suppressions.txt --error-exitcode=1 -q \
  -I include -I runtime -I runtime/load -I runtime/build -I runtime/solve \
  -I runtime/analyse -I runtime/output -I runtime/cli -I blocks/core -I blocks/fdc \
  runtime blocks
