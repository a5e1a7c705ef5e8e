#!/bin/bash
# Every spec given is derived in 10 separate processes (scripts/check-deterministic); prints one line per spec and
# the counts. GiNaC's term order changes from process to process; none of it may reach a header.
# usage: deterministic.sh OMNIGEN SPEC[:derive options] ...
set -uo pipefail
omnigen=$1; shift
here="$(cd "$(dirname "$0")" && pwd)"
passed=0 failed=0
for item in "$@"; do
  spec=${item%%:*}; opts=""; [ "$item" != "$spec" ] && opts=${item#*:}
  # shellcheck disable=SC2086
  if out=$("$here/../../scripts/check-deterministic" "$omnigen" "$spec" $opts 2>&1); then
    passed=$((passed + 1)); echo "$(basename "$spec") $opts: identical in 10 processes"
  else
    failed=$((failed + 1)); echo "FAIL $(basename "$spec") $opts:"; echo "$out" | head -20
  fi
done
echo "specs: $((passed + failed)), byte-identical over 10 processes: $passed, differing: $failed"
[ "$failed" -eq 0 ]
