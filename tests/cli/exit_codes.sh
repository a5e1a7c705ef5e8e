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
# The command line (CLI11, docs/cli.md): each command's own help; a value missing, an option given twice, a stray
# word: exit 2 with the command's name and the option.
expect 0 "usage: omnigen derive SPEC -o DIR" -- "$omnigen" derive --help
grep -q -- "--fold p1,p2,...|all  turn the named parameters" "$tmp/out" || { echo "FAIL: derive --help does not describe --fold"; fail=1; }
expect 2 "omnigen derive: error: option -o expects a value" -- "$omnigen" derive "$root/specs/zeidis2019.yaml" -o
expect 2 "omnigen derive: error: option -o is given more than once" -- "$omnigen" derive "$root/specs/zeidis2019.yaml" -o "$tmp/a" -o "$tmp/b"
[ -e "$tmp/a" ] || [ -e "$tmp/b" ] && { echo "FAIL: derive wrote with a refused command line"; fail=1; }
expect 2 "omnigen ring: error: unexpected argument 'extra'" -- "$omnigen" ring --wheels 3 extra
expect 2 "omnigen: error: missing command" -- "$omnigen"
expect 0 "formulas: numeric" -- "$omnigen" check "$root/specs/zeidis2019.yaml" --formulas=numeric
expect 0 "omnigen" -- "$omnigen" --version
expect 0 "" -- "$omnigen" derive "$root/specs/zeidis2019.yaml" -o "$tmp/gen"
# Units convert, and the header says what was given; a bare angle beyond a turn warns on stderr (exit 0).
cat > "$tmp/mm.yaml" <<'SPEC'
name: mm
parameters: {R: {value: 50, unit: mm, description: wheel radius}, L: 0.2}
platform: {mass: 4, inertia: 0.1}
wheels:
  - {name: a, position: [L, 0], drive_angle: 360, radius: R, inertia_axial: 4e-4}
  - {name: b, position: [-L/2, L*sqrt(3)/2], drive_angle: 210deg, radius: R, inertia_axial: 4e-4}
  - {name: c, position: [-L/2, -L*sqrt(3)/2], drive_angle: 330deg, radius: R, inertia_axial: 4e-4}
SPEC
expect 0 "did you mean 360deg?" -- "$omnigen" derive "$tmp/mm.yaml" -o "$tmp/gen"
grep -q 'R = 0.050000000000000003 \[m\] (given as 50 mm)' "$tmp/gen/mm.hpp" || { echo "FAIL: the header does not state R in SI with its given unit"; grep ' R = ' "$tmp/gen/mm.hpp"; fail=1; }
[ "$fail" = 0 ] && echo "cli exit codes: all passed"
exit $fail
