# Shared by the CLI tests (sourced): a temporary folder, a failure flag, and
#   expect STATUS PATTERN -- command...
# which runs the command, checks its exit status and that stdout or stderr contains PATTERN (if not empty).
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0
expect() {
  local want="$1" pattern="$2"; shift 3
  "$@" > "$tmp/out" 2> "$tmp/err"; local got=$?
  if [ "$got" != "$want" ]; then echo "FAIL: '$*' exited $got, expected $want"; cat "$tmp/err"; fail=1; return; fi
  if [ -n "$pattern" ] && ! grep -q -- "$pattern" "$tmp/err" "$tmp/out"; then
    echo "FAIL: '$*' did not print '$pattern'"; cat "$tmp/out" "$tmp/err"; fail=1; fi
}
