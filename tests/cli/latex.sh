#!/bin/bash
# omnigen show --latex writes a complete LaTeX document for a plane and a sphere spec: one \documentclass, matching
# \begin/\end pairs in order, balanced braces and $ signs, every underscore outside math escaped; compiled with
# pdflatex when one is installed (scripts/setup does not install TeX: the structural checks always run).
# usage: latex.sh OMNIGEN ROOT
omnigen=$1; root=$2
source "$(dirname "$0")/expect.sh"
for spec in zeidis2019 sphere_fig8b; do
  f="$tmp/$spec.tex"
  "$omnigen" show "$root/specs/$spec.yaml" --latex > "$f" || { echo "FAIL: show --latex $spec"; fail=1; continue; }
  python3 - "$f" <<'PY' || { echo "FAIL: $spec.tex is not a well-formed LaTeX document"; fail=1; }
import re, sys
t = open(sys.argv[1]).read()
assert t.startswith("\\documentclass{article}") and t.count("\\documentclass") == 1, "documentclass"
assert t.rstrip().endswith("\\end{document}"), "end{document}"
stack = []
for kind, env in re.findall(r"\\(begin|end)\{([a-z*]+)\}", t):
    if kind == "begin": stack.append(env)
    else: assert stack and stack.pop() == env, "unbalanced " + env
assert not stack, "unclosed " + str(stack)
depth = 0
for i, ch in enumerate(t):
    if ch in "{}" and i and t[i - 1] == "\\": continue
    depth += ch == "{"; depth -= ch == "}"
    assert depth >= 0, "brace closed at %d" % i
assert depth == 0, "braces"
# outside math (align*, equation*, $...$) no raw underscore
text = re.sub(r"\\begin\{(align\*|equation\*)\}.*?\\end\{\1\}", "", t, flags=re.S)
text = re.sub(r"\$[^$]*\$", "", text)
assert text.count("$") == 0, "unbalanced $"
assert not re.search(r"(?<!\\)_", text), "raw underscore in text"
assert t.count("\\begin{align*}") >= 5, "fewer than five equation blocks"
PY
  if command -v pdflatex > /dev/null; then
    (cd "$tmp" && pdflatex -interaction=nonstopmode -halt-on-error "$spec.tex" > /dev/null) || { echo "FAIL: pdflatex $spec.tex"; fail=1; }
    echo "$spec: compiled with pdflatex"
  else
    echo "$spec: structure checked (no pdflatex installed)"
  fi
done
# The symbols of the papers.
grep -q 'cos(\\varphi)' "$tmp/zeidis2019.tex" || { echo "FAIL: the heading not typeset as varphi"; fail=1; }
grep -q '\\widehat{I}_{11}' "$tmp/sphere_fig8b.tex" || { echo "FAIL: I-hat not typeset"; fail=1; }
grep -q '\\omega' "$tmp/zeidis2019.tex" || { echo "FAIL: omega not typeset"; fail=1; }
exit $fail
