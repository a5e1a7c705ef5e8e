#!/bin/bash
# Outputs are atomic and only where asked: a failed write leaves neither the output nor a temporary behind, a
# successful one leaves exactly the output, and a bad input leaves an existing output untouched.
# usage: output_safety.sh OMNIGEN OMNISIM SOURCE_DIR
set -uo pipefail
omnigen="$1"; omnisim="$2"; root="$3"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
passed=0; failed=0
ok() { echo "ok: $1"; passed=$((passed + 1)); }
fail() { echo "FAIL: $1"; failed=$((failed + 1)); }
only() {  # description, folder, expected listing
  local got; got=$(cd "$2" && find . -mindepth 1 | sort | tr '\n' ' ')
  [ "$got" = "$3" ] && ok "$1" || fail "$1: folder holds '$got', expected '$3'"
}
cd "$tmp"
# Success: the header and nothing else (no temporary left).
mkdir gen && "$omnigen" derive "$root/specs/kiwi3.yaml" -o gen > /dev/null 2>&1
only "derive writes only DIR/<name>.hpp" gen "./kiwi3.hpp "
# The output path is taken by a folder: exit 2, a message naming it, no temporary left.
mkdir -p blocked/kiwi3.hpp
"$omnigen" derive "$root/specs/kiwi3.yaml" -o blocked > out 2> err; rc=$?
[ $rc = 2 ] && grep -q "blocked/kiwi3.hpp" err && ok "derive onto a folder: exit 2 naming it" || fail "derive onto a folder: exit $rc, $(cat err)"
only "derive onto a folder leaves no temporary" blocked "./kiwi3.hpp "
# A bad spec does not touch an existing output.
cp gen/kiwi3.hpp before.hpp
printf 'name: kiwi3\nsurface: plane\nplatform: {mass: -1, inertia: 1}\nwheels: []\n' > bad.yaml
"$omnigen" derive bad.yaml -o gen > /dev/null 2>&1; rc=$?
[ $rc = 2 ] && cmp -s before.hpp gen/kiwi3.hpp && ok "a bad spec leaves the existing header as it was" || fail "bad spec: exit $rc or header changed"
only "nothing else written by the failed derive" gen "./kiwi3.hpp "
# omnisim: the same for a CSV output onto a folder, and nothing in the working folder.
mkdir -p sim/out.csv
"$omnisim" simulate --model kiwi3 --t-end 0.1 --dt 0.05 -o sim/out.csv > /dev/null 2> err; rc=$?
[ $rc = 2 ] && ok "omnisim -o onto a folder: exit 2" || fail "omnisim -o onto a folder: exit $rc"
only "omnisim leaves no temporary" sim "./out.csv "
# --plot: the figure is renamed into place too (omnigen/atomic_file.hpp); onto a folder it is refused, exit 2,
# with nothing left beside it (needs gnuplot, as the plot tests do).
mkdir -p fig/run.png
"$omnisim" simulate --model kiwi3 --t-end 0.1 --dt 0.05 --plot fig/run.png > /dev/null 2> err; rc=$?
[ $rc = 2 ] && grep -q -- "--plot: cannot write 'fig/run.png'" err && ok "omnisim --plot onto a folder: exit 2, named" ||
  { fail "omnisim --plot onto a folder: exit $rc"; cat err; }
only "omnisim --plot leaves no temporary" fig "./run.png "
"$omnisim" simulate --model kiwi3 --t-end 0.1 --dt 0.05 --plot fig/ok.svg > /dev/null 2> err; rc=$?
[ $rc = 0 ] && [ -s fig/ok.svg ] && ok "omnisim --plot writes the figure" || { fail "omnisim --plot: exit $rc"; cat err; }
only "no stray files in the working folder" . "./bad.yaml ./before.hpp ./blocked ./blocked/kiwi3.hpp ./err ./fig ./fig/ok.svg ./fig/run.png ./gen ./gen/kiwi3.hpp ./out ./sim ./sim/out.csv "
echo "output safety: $passed passed, $failed failed"
[ $failed = 0 ]
