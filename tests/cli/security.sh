#!/bin/bash
# Specs and logs are data, never code (issue 19, docs/security.md): the two injections found, and the other
# places where outside text meets the compiler, gnuplot, JSON or a terminal.
# usage: security.sh OMNIGEN OMNISIM SOURCE_DIR
set -u
omnigen=$(realpath "$1"); omnisim=$(realpath "$2"); root=$(realpath "$3")
source "$(dirname "$0")/expect.sh"
cd "$tmp"
export OMNIGEN_CACHE_DIR="$tmp/cache"
gone() {  # description, file pattern: nothing matching may exist in the working folder (removed for the next check)
  if compgen -G "$2" > /dev/null; then echo "FAIL: $1: $(ls -d $2)"; fail=1; rm -rf $2; else echo "ok: $1"; fi
}
no_raw_controls() {  # description, file: no byte 0x00-0x08, 0x0b-0x1f or 0x7f in it
  if LC_ALL=C grep -q $'[\x01-\x08\x0b-\x1f\x7f]' "$2"; then echo "FAIL: $1: raw control characters in $(od -c "$2" | head -5)"; fail=1
  else echo "ok: $1"; fi
}
sed -n '/^wheels:/,$p' "$root/specs/kiwi3.yaml" > wheels.yaml
spec() {  # file, m0's description as a YAML double-quoted string (escapes allowed)
  { printf 'name: evil\nsurface: plane\nparameters:\n'
    printf '  m0: {value: 2.4, unit: kg, description: "%s"}\n' "$2"
    printf '  J0: 0.03\n  mw: 0.2\n  Ja: 9.0e-5\n  Jd: 5.0e-5\n  r: 0.03\n  L: 0.15\nplatform: {mass: m0, inertia: J0}\n'
    cat wheels.yaml; } > "$1"
}

# 1. A description with a newline wrote code into the header, which omnisim compiled, loaded and ran (the
#    process died with SIGILL). Now: rejected, file:line:column naming the character, exit 2, nothing written.
spec ctor.yaml 'mass\n__attribute__((constructor)) static void f() { __builtin_trap(); }\n// '
expect 2 "ctor.yaml:4:.*error: field 'parameters.m0.description': .*U+000A (line feed)" -- "$omnisim" simulate --model ctor.yaml --t-end 0.1 --dt 0.05
expect 2 "ctor.yaml:4:.*U+000A (line feed)" -- "$omnigen" derive ctor.yaml -o gen
gone "a rejected spec writes no header" "gen/*"
spec bidi.yaml 'mass \u202e tricky'
expect 2 "bidi.yaml:4:.*U+202E (bidirectional control)" -- "$omnigen" derive bidi.yaml -o gen
# Text that is accepted stays inside its comment: */, quotes, a trailing backslash, ??/ (a trigraph backslash).
spec comment.yaml '*/ static int injected_a = 1; /* \" ; static int injected_b = 2; // ??/'
expect 0 "" -- "$omnigen" derive comment.yaml -o gen
g++ -std=c++17 -fsyntax-only -Wall -Wextra -Wpedantic -Werror -x c++ gen/evil.hpp > cc.log 2>&1 || { echo "FAIL: the header does not compile"; cat cc.log; fail=1; }
grep -v '^//' gen/evil.hpp | grep -q injected && { echo "FAIL: description text outside the comments"; fail=1; }
spec backslash.yaml 'ends in a backslash \\'
expect 0 "" -- "$omnigen" derive backslash.yaml -o gen2
g++ -std=c++17 -fsyntax-only -Wall -Wextra -Wpedantic -Werror -x c++ gen2/evil.hpp > cc.log 2>&1 || { echo "FAIL: a trailing backslash breaks the header"; cat cc.log; fail=1; }
# The spec's path goes into the banner: a file name holding a newline and code stays in the comment.
path=$'k\nstatic int injected_path = 1;\n.yaml'
cp "$root/specs/kiwi3.yaml" "$path"
expect 0 "" -- "$omnigen" derive "$path" -o gen3
g++ -std=c++17 -fsyntax-only -Wall -Wextra -Wpedantic -Werror -x c++ gen3/kiwi3.hpp > cc.log 2>&1 || { echo "FAIL: a spec path with a newline breaks the header"; cat cc.log; fail=1; }
grep -v '^//' gen3/kiwi3.hpp | grep -q injected_path && { echo "FAIL: the spec path left the banner comment"; fail=1; }
# --name becomes the namespace and the file name: an identifier or exit 2.
expect 2 "--name expects an identifier" -- "$omnigen" derive "$root/specs/kiwi3.yaml" -o gen4 --name 'x { int injected; } namespace y'
gone "a bad --name writes nothing" "gen4/*"
expect 2 "--name expects an identifier" -- "$omnigen" ring --wheels 3 --name $'x\nparameters: {p: 1}'

# 2. A log's file name went into a double-quoted gnuplot title, where gnuplot runs backquoted commands.
"$omnisim" simulate --model kiwi3 --input tau_w1=0.05,tau_w2=-0.02,tau_w3=0.03 --param m0=3 --t-end 2 --dt 0.01 -o sim.csv || fail=1
cp sim.csv log.csv  # with the torques applied (simulate writes tau_w1..3)
cp log.csv 'x`touch PWNED`.txt'
expect 0 "" -- "$omnisim" fit --model kiwi3 --log 'x`touch PWNED`.txt' --free m0 --plot fit.png
gone "a backquoted command in a log's name is not run" "PWNED*"
[ "$(head -c 4 fit.png | od -An -tx1 | tr -d ' ')" = "89504e47" ] && echo "ok: the figure is drawn" || { echo "FAIL: no PNG"; fail=1; }
# Quotes, backslashes, semicolons, macros and newlines in every name that reaches gnuplot (logs, figure, data).
weird=$'q\'u"o\\te;`touch PWNED2`;@GPVAL_PWD;system("touch PWNED3")\n;print 1'
cp log.csv "$weird.csv"
expect 0 "" -- "$omnisim" fit --model kiwi3 --log "$weird.csv" --validate "$weird.csv" --free m0 --plot "$weird.svg"
gone "quotes, backslashes, semicolons in names run nothing" "PWNED*"
[ -s "$weird.svg" ] && echo "ok: SVG under a weird name" || { echo "FAIL: no SVG"; fail=1; }
grep -aqF ';`touch PWNED2`;@GPVAL_PWD;system("touch PWNED3")\x0a;print 1.csv: angle_w1</text>' "$weird.svg" &&
  echo "ok: the name is shown as text in the title" || { echo "FAIL: the title does not show the name as written"; fail=1; }
# gnuplot reads a data file name starting with '<' as a command and an output starting with '|' as a pipe.
expect 0 "" -- "$omnisim" simulate --model kiwi3 --t-end 0.2 --dt 0.01 -o '<touch PWNED4' --plot "$weird.png"
gone "an output named '<command' runs nothing" "PWNED*"
expect 0 "" -- "$omnisim" simulate --model kiwi3 --t-end 0.2 --dt 0.01 --plot '|touch PWNED5;.png'
gone "a figure named '|command' runs nothing" "PWNED*"

# No shell for the model cache either: a spec path with quotes and $(...) is one argument; CXX is split into words.
cp "$root/specs/kiwi3.yaml" "k\$(touch PWNED6)'\";.yaml"
expect 0 "" -- "$omnisim" eval --model "./k\$(touch PWNED6)'\";.yaml" --state v1=1
gone "a spec path is no shell text" "PWNED*"
rm -rf cache
CXX='env OMNI_TEST_WORD=1 c++' expect 0 "" -- "$omnisim" eval --model "$root/specs/kiwi3.yaml" --state v1=1
rm -rf cache
CXX='c++ ; touch PWNED7' expect 1 "compiling the generated model failed" -- "$omnisim" eval --model "$root/specs/kiwi3.yaml" --state v1=1
gone "CXX is split into words, not given to a shell" "PWNED*"
rm -rf cache
CXX='"c++' expect 2 "CXX: error: unclosed \"" -- "$omnisim" eval --model "$root/specs/kiwi3.yaml" --state v1=1

# 3. JSON: a file name that is not UTF-8 or holds control characters gives valid JSON (U+FFFD for the bad byte).
bad=$'v\xff\x01"\\.csv'
cp log.csv "$bad"
expect 0 "" -- "$omnisim" fit --model kiwi3 --log log.csv --validate "$bad" --free m0 --json
python3 -c 'import json, sys; d = json.loads(open(sys.argv[1], "rb").read().decode("utf-8")); assert d["validation"][0]["file"] == "v\ufffd\u0001\"\\.csv", d["validation"][0]["file"]' out \
  && echo "ok: JSON with a non-UTF-8 file name" || { echo "FAIL: invalid JSON"; cat out; fail=1; }

# 4. Terminals: a crafted name in an error message cannot clear the screen or set the window title.
expect 2 "" -- "$omnigen" derive $'\e[2J\e]0;owned\a.yaml' -o gen5
no_raw_controls "omnigen: escape sequences in a file name are escaped" err
grep -qF '\x1b[2J\x1b]0;owned\x07.yaml' err && echo "ok: shown as \\x1b" || { echo "FAIL: not shown escaped"; cat err; fail=1; }
expect 2 "" -- "$omnisim" simulate --model kiwi3 --t-end 1 --dt 0.1 --init $'\e[31mred\r=1'
no_raw_controls "omnisim: escape sequences in an option are escaped" err
printf 't,\e[2Jx\n0,1\n1,2\n' > esc.csv
expect 2 "" -- "$omnisim" fit --model kiwi3 --log esc.csv --free m0
no_raw_controls "omnisim fit: escape sequences in a CSV header are escaped" err
spec ansi.yaml 'mass'
sed -i 's/^  J0: 0.03/  "J0\\e[2J": 0.03/' ansi.yaml
expect 2 "" -- "$omnigen" derive ansi.yaml -o gen6
no_raw_controls "omnigen: escape sequences in a spec key are escaped" err
exit $fail
