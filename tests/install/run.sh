#!/bin/sh
# Installs this build into a temporary prefix and checks that it works as
# an installed C library: a program built with `pkg-config --cflags --libs
# fdc` and one built with CMake's find_package(fdc) (shared and static)
# open a diagram that includes the installed FDC library; the installed
# fdcrun runs from another directory; and all of it still works after the
# whole prefix has been moved elsewhere (nothing in it names its prefix).
# With PYTHON given, the installed Python package fdc is imported from the
# prefix and flies the Beaver for two seconds with the installed libfdc.so.
#   run.sh BUILD_DIR SOURCE_DIR [PYTHON]
set -eu
build=$1
src=$2
python=${3:-}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# Nothing from the build or source tree may help the installed copy.
unset FDC_LIB_PATH FDC_LIBRARY PYTHONPATH
fail() {
  echo "install test: $*" >&2
  exit 1
}

cmake --install "$build" --prefix "$work/prefix" >/dev/null
# A diagram outside both trees that includes the library by lib=.
cp "$src/diagrams/beaver.xml" "$work/beaver.xml"
sed -i 's/stop="60"/stop="2"/' "$work/beaver.xml"

check_program() { # name, executable
  out=$(cd / && "$2" "$work/beaver.xml" "$work/$1.csv") || fail "$1 failed: $out"
  # The Beaver's 12 states, named as FDC names them (beaver-model.md).
  names="V alpha beta p q r psi theta phi xe ye H"
  echo "$out" | grep -q "^states 12: $(echo " $names" | sed 's/ / beaver.x./g;s/^ //')$" ||
    fail "$1: unexpected states: $out"
  # A trimmed point in still air: every rate but xe's and ye's far below 1e-6.
  for s in V alpha beta p q r psi theta phi H; do
    d=$(echo "$out" | sed -n "s/^dx beaver.x.$s //p")
    awk "BEGIN { exit !($d < 1e-6 && $d > -1e-6) }" || fail "$1: d$s/dt is $d, not trimmed"
  done
  # 0 to 2 s every 0.1 s: a header and 21 rows.
  rows=$(wc -l <"$work/$1.csv")
  [ "$rows" -eq 22 ] || fail "$1: $rows lines of CSV, expected 22"
}

check_all() { # prefix
  prefix=$1
  export PKG_CONFIG_PATH="$prefix/lib/pkgconfig:$prefix/lib/x86_64-linux-gnu/pkgconfig"
  [ "$(pkg-config --variable=prefix fdc | xargs realpath)" = "$(realpath "$prefix")" ] ||
    fail "fdc.pc gives prefix $(pkg-config --variable=prefix fdc), installed in $prefix"
  # shellcheck disable=SC2046
  cc -o "$work/by_pkgconfig" "$src/tests/install/example.c" $(pkg-config --cflags --libs fdc) \
    -Wl,-rpath,"$(pkg-config --variable=libdir fdc)" || fail "pkg-config build failed"
  check_program by_pkgconfig "$work/by_pkgconfig"

  rm -rf "$work/proj" "$work/proj-build"
  mkdir "$work/proj"
  cp "$src/tests/install/example.c" "$work/proj/"
  cat >"$work/proj/CMakeLists.txt" <<'CMAKE'
cmake_minimum_required(VERSION 3.18)
project(uses_fdc C)
find_package(fdc REQUIRED)
add_executable(shared example.c)
target_link_libraries(shared PRIVATE fdc::fdc)
add_executable(static example.c)
target_link_libraries(static PRIVATE fdc::fdc_static)
CMAKE
  cmake -S "$work/proj" -B "$work/proj-build" -DCMAKE_PREFIX_PATH="$prefix" >/dev/null ||
    fail "find_package(fdc) failed"
  cmake --build "$work/proj-build" >/dev/null || fail "find_package build failed"
  check_program find_package_shared "$work/proj-build/shared"
  check_program find_package_static "$work/proj-build/static"

  # The installed fdcrun, from another directory, finds its libfdc.so and
  # its FDC library by its own location.
  ldd "$prefix/bin/fdcrun" | grep -q "libfdc.so.0 => $prefix/" ||
    fail "installed fdcrun does not load the installed libfdc.so: $(ldd "$prefix/bin/fdcrun" | grep fdc)"
  printf '<diagram name="x"><include lib="no_such_file.xml"/></diagram>\n' >"$work/nolib.xml"
  searched=$(cd / && "$prefix/bin/fdcrun" check "$work/nolib.xml" 2>&1 | sed -n 's/.*note: searched //p')
  [ "$searched" = "$(realpath "$prefix/share/fdc/lib")" ] ||
    fail "installed fdcrun searches '$searched', not only its own share/fdc/lib"
  (cd / && "$prefix/bin/fdcrun" "$work/beaver.xml" -o "$work/fdcrun.csv") ||
    fail "installed fdcrun failed"
  [ "$(wc -l <"$work/fdcrun.csv")" -eq 22 ] || fail "installed fdcrun wrote a short CSV"

  [ -n "$python" ] || return 0
  # The Python package, from the prefix alone: its libfdc.so is the
  # installed one, the diagram's lib= include the installed library.
  out=$(cd / && PYTHONPATH="$prefix/lib/python3/dist-packages" "$python" -c "
import fdc, os, sys
prefix = os.path.realpath(sys.argv[2])
assert os.path.realpath(fdc.__file__).startswith(prefix + '/'), fdc.__file__
assert os.path.realpath(fdc._capi.lib._name).startswith(prefix + '/'), fdc._capi.lib._name
m = fdc.Model(sys.argv[1])
r = m.run(stop=2)
print(len(r), '%.6f' % r['beaver.x.V'][-1], '%.4f' % r['beaver.x.H'][-1])
" "$work/beaver.xml" "$prefix" 2>&1) || fail "installed Python package failed: $out"
  # 21 rows from 0 to 2 s; the trimmed Beaver keeps V = 35 and H = 609.6.
  [ "$out" = "21 35.000000 609.6000" ] || fail "installed Python package: $out"
}

check_all "$work/prefix"
mv "$work/prefix" "$work/moved"
check_all "$work/moved"
echo "install test: passed (pkg-config, find_package shared and static, fdcrun${python:+, Python}; moved prefix)"
