#!/usr/bin/env bash
# The library's surface (the architecture issue, item 6): installs the
# build into a fresh prefix, builds docs/library_example.c against the installed copy with
# pkg-config only, runs it, checks the man page and the bash completion (issue 15), that the
# installed program writes and runs a new machine (cutdrive init) away from the source tree, and
# that libcutdrive.so exports exactly the functions that core/cutdrive.h declares (CD_API),
# nothing internal, libcutdrive_batch.so those of optim/cutdrive_batch.h, and that the installed
# Python module finds the installed libraries and runs (issue 18).
# usage: install_check.sh BUILD_DIR   (from the repository root)
set -euo pipefail
build=$1
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
cmake --install "$build" --prefix "$prefix" >/dev/null
libdir=$(dirname "$(find "$prefix" -name 'libcutdrive.so' | head -1)")
pcdir=$(dirname "$(find "$prefix" -name cutdrive.pc | head -1)")
test -x "$prefix/bin/cutdrive" || { echo "FAILED: no program installed"; exit 1; }
test -f "$prefix/include/cutdrive.h" || { echo "FAILED: no header installed"; exit 1; }
flags=$(PKG_CONFIG_PATH=$pcdir pkg-config --cflags --libs cutdrive)
# a sanitizer build's library needs its runtime in the program too
san=""
[ -n "${CUTDRIVE_SANITIZED:-}" ] && san="-fsanitize=address,undefined"
cc -std=c11 -Wall -Wextra $san -o "$prefix/example" docs/library_example.c $flags
out=$(LD_LIBRARY_PATH=$libdir "$prefix/example")
echo "$out" | tail -2
echo "$out" | grep -Eq "mean motor torque [0-9.]+ N m" || { echo "FAILED: the installed example did not run"; exit 1; }
# the installed program needs no source tree: `cutdrive init` writes a machine from the data
# compiled into it, in a folder away from the repository, and the written case runs there
listed=$(cd "$prefix" && ./bin/cutdrive init machine-b newb >/dev/null &&
         ./bin/cutdrive simulate newb/shock.ini --set run.duration_s=2.1 --quiet &&
         ./bin/cutdrive params newb/shock.ini --format csv) ||
  { echo "FAILED: the installed cutdrive init did not write a machine that runs"; exit 1; }
grep -q '^drive,hm,on,word,on,newb/machine.ini:' <<< "$listed" ||
  { echo "FAILED: cutdrive params does not list the written machine's keys"; exit 1; }
# the installed program packs the slave installed with it (LIBDIR/cutdrive/cutdrive_fmu.so) into an
# FMU, and the slave exports the FMI functions only
(cd "$prefix" && ./bin/cutdrive export-fmu newb/shock.ini --out newb/b.fmu >/dev/null) ||
  { echo "FAILED: the installed cutdrive export-fmu did not write an FMU"; exit 1; }
slave=$(find "$prefix" -name cutdrive_fmu.so | head -1)
test -n "$slave" || { echo "FAILED: no FMU slave library installed"; exit 1; }
others=$(nm -D --defined-only "$slave" | awk '$2 == "T" {print $3}' | grep -v '^fmi2' || true)
[ -z "$others" ] || { echo "FAILED: the FMU slave exports more than fmi2*: $others"; exit 1; }
# the man page and the bash completion, generated from the program's command table
man=$(find "$prefix" -path '*/man1/cutdrive.1' | head -1)
test -n "$man" || { echo "FAILED: no man page installed (man1/cutdrive.1)"; exit 1; }
grep -q '^\.TH CUTDRIVE 1 ' "$man" || { echo "FAILED: $man has no .TH line"; exit 1; }
# (man-db and groff may be missing on a base system: each check runs where its tool is)
if command -v groff >/dev/null; then
  warnings=$(groff -man -Tutf8 -ww -z "$man" 2>&1)
  [ -z "$warnings" ] || { echo "FAILED: groff warns about $man: $warnings"; exit 1; }
fi
if command -v man >/dev/null; then
  MANWIDTH=80 man -l "$man" 2>/dev/null | grep -q 'cutdrive simulate' || { echo "FAILED: man -l $man shows no simulate"; exit 1; }
fi
completion=$prefix/share/bash-completion/completions/cutdrive
test -f "$completion" || { echo "FAILED: no bash completion installed ($completion)"; exit 1; }
bash -n "$completion" || { echo "FAILED: $completion is not valid bash"; exit 1; }
got=$(bash -c 'source "$1"; COMP_WORDS=(cutdrive fit-m); COMP_CWORD=1; _cutdrive; echo "${COMPREPLY[*]}"' _ "$completion")
[ "$got" = fit-motor ] || { echo "FAILED: the installed completion completes 'fit-m' to '$got'"; exit 1; }
# exported functions against the header's declarations: libcutdrive.so's against core/cutdrive.h,
# libcutdrive_batch.so's against optim/cutdrive_batch.h (it links libcutdrive.so for the core)
exports_match() { # LIBRARY HEADER: prints the count; fails with the difference
  local exported declared
  exported=$(nm -D --defined-only "$libdir/$1" | awk '$2 == "T" {print $3}' | sort)
  declared=$(grep -o '^CD_API [^(]*(' "$2" | sed 's/($//; s/.*[ *]//' | sort)
  if [ "$exported" != "$declared" ]; then
    echo "FAILED: $1 exports differ from $2's declarations:" >&2
    diff <(echo "$declared") <(echo "$exported") >&2 || true
    return 1
  fi
  echo "$declared" | wc -l
}
test -f "$prefix/include/cutdrive_batch.h" || { echo "FAILED: cutdrive_batch.h not installed"; exit 1; }
n_core=$(exports_match libcutdrive.so core/cutdrive.h) || exit 1
n_batch=$(exports_match libcutdrive_batch.so optim/cutdrive_batch.h) || exit 1
# the Python module (issue 18): installed in Debian's layout, it finds the installed libraries by
# itself (no LD_LIBRARY_PATH), says the program's version and runs the machine init wrote, to the
# program's figures. (A sanitizer build's library cannot be loaded into an uninstrumented python3.)
if [ -z "${CUTDRIVE_SANITIZED:-}" ] && [ -x /usr/bin/python3 ]; then
  pkg=$prefix/lib/python3/dist-packages
  test -f "$pkg/cutdrive/__init__.py" -a -f "$pkg/cutdrive/_paths.py" ||
    { echo "FAILED: the Python module is not installed under $pkg/cutdrive"; exit 1; }
  (cd "$prefix" && ./bin/cutdrive simulate newb/shock.ini --set run.duration_s=2.1 --summary summary.json --quiet)
  got=$(cd "$prefix" && env -u LD_LIBRARY_PATH -u CUTDRIVE_LIBRARY_DIR PYTHONPATH="$pkg" /usr/bin/python3 -c '
import json, cutdrive
r = cutdrive.Case("newb/shock.ini", **{"run.duration_s": 2.1}).run()
want = json.load(open("summary.json"))
print(cutdrive.version(), r.status, all(r.summary[k] == want[k] for k in r.summary))') ||
    { echo "FAILED: the installed Python module does not load or run"; exit 1; }
  want="$("$prefix/bin/cutdrive" version | awk '{print $2}') ok True"
  echo "python module: cutdrive.version(), status, summary equal to the program's: $got"
  [ "$got" = "$want" ] || { echo "FAILED: the installed Python module says '$got', expected '$want'"; exit 1; }
fi
echo "install check: $n_core functions exported, all declared in cutdrive.h; $n_batch in cutdrive_batch.h; 1 passed, 0 failed"
