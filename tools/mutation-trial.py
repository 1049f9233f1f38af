#!/usr/bin/env python3
"""The mutation trial: applies each small bug of a list (tools/mutations.txt)
one at a time to the source tree, rebuilds, runs the test suite, and reports
the mutations the suite did not catch (the survivors). The tree is restored
after each one, whatever happens.

    tools/mutation-trial.py [--build DIR] [--list FILE] [--tests REGEX]
                            [--exclude REGEX] [--lines N,M,...]

Exit status: 0 when every mutation was caught, 1 when any survived, 2 on a
bad list (a text that is not in its file exactly once).
"""
import argparse
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent


def read_list(path):
    mutations = []
    for number, line in enumerate(path.read_text().splitlines(), 1):
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        parts = [p.strip().replace("\\n", "\n") for p in line.split(" | ")]
        if len(parts) != 3:
            sys.exit(f"{path}:{number}: write FILE | TEXT | MUTATED TEXT")
        mutations.append((number, *parts))
    return mutations


def run(cmd, cwd):
    return subprocess.run(cmd, cwd=cwd, stdout=subprocess.DEVNULL,
                          stderr=subprocess.DEVNULL).returncode


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--build", default="build-mutation")
    ap.add_argument("--list", default=str(ROOT / "tools" / "mutations.txt"))
    ap.add_argument("--tests", default="", help="ctest -R regex (default: all)")
    ap.add_argument("--exclude", default="style/",
                    help="ctest -E regex (default: style/, which no mutation "
                    "of behaviour can fail)")
    ap.add_argument("--lines", default="",
                    help="run only the mutations on these lines of the list "
                    "(say, the survivors of an earlier trial)")
    args = ap.parse_args()
    build = ROOT / args.build
    mutations = read_list(pathlib.Path(args.list))
    if args.lines:
        wanted = {int(n) for n in args.lines.split(",")}
        mutations = [m for m in mutations if m[0] in wanted]
    for number, name, before, after in mutations:
        text = (ROOT / name).read_text()
        if text.count(before) != 1:
            print(f"list line {number}: the text is in {name} "
                  f"{text.count(before)} times, not once", file=sys.stderr)
            return 2
    if run(["cmake", "-S", str(ROOT), "-B", str(build), "-DFDC_WERROR=OFF",
            "-DFDC_BENCH=OFF"], ROOT) != 0:
        print("cmake failed", file=sys.stderr)
        return 2
    survivors = []
    for number, name, before, after in mutations:
        path = ROOT / name
        original = path.read_text()
        try:
            path.write_text(original.replace(before, after))
            if run(["cmake", "--build", str(build), "-j2"], ROOT) != 0:
                verdict = "caught (does not build)"
            else:
                # One failing test catches the mutation: the rest need not run.
                cmd = ["ctest", "--test-dir", str(build), "-j2", "--stop-on-failure",
                       "-E", args.exclude]
                if args.tests:
                    cmd += ["-R", args.tests]
                caught = run(cmd, ROOT) != 0
                verdict = "caught" if caught else "SURVIVED"
                if not caught:
                    survivors.append((number, name))
        finally:
            path.write_text(original)
        print(f"{number:4d} {name}: {verdict}", flush=True)
    run(["cmake", "--build", str(build), "-j2"], ROOT)
    print(f"{len(mutations) - len(survivors)} of {len(mutations)} caught; "
          f"{len(survivors)} survived" +
          "".join(f"\n  line {n}: {f}" for n, f in survivors))
    return 1 if survivors else 0


if __name__ == "__main__":
    sys.exit(main())
