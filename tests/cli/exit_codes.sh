#!/bin/bash
# The CLI contract: bad input exits 2 with a message naming the file, and writes nothing; success exits 0.
set -u
omnigen="$1"; root="$2"
source "$(dirname "$0")/expect.sh"
printf 'name: bad\nplatform: {mass: -1, inertia: 1}\nwheels: []\n' > "$tmp/bad.yaml"
expect 2 "bad.yaml:2:" -- "$omnigen" derive "$tmp/bad.yaml" -o "$tmp/gen"
[ -e "$tmp/gen/bad.hpp" ] && { echo "FAIL: output written for a bad spec"; fail=1; }
expect 2 "cannot open" -- "$omnigen" show "$tmp/missing.yaml"
expect 2 "unknown command" -- "$omnigen" frobnicate
expect 2 "unknown option" -- "$omnigen" show "$root/specs/zeidis2019.yaml" --bogus
expect 2 "--formulas expects auto, symbolic or numeric" -- "$omnigen" check "$root/specs/zeidis2019.yaml" --formulas exact
expect 0 "formulas: numeric" -- "$omnigen" check "$root/specs/zeidis2019.yaml" --formulas numeric
expect 0 "usage" -- "$omnigen" --help
expect 0 "omnigen" -- "$omnigen" --version
expect 0 "" -- "$omnigen" derive "$root/specs/zeidis2019.yaml" -o "$tmp/gen"
[ "$fail" = 0 ] && echo "cli exit codes: all passed"
exit $fail
