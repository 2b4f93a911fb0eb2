#!/usr/bin/env bash
# Claim: --version/--help/info succeed; unknown subcommands and options print one line and exit 2.
set -u
exe="$1"
fail=0
check() {  # check <expected rc> <max stderr lines> args...
  local want=$1 maxlines=$2; shift 2
  local err rc
  err=$("$exe" "$@" 2>&1 >/dev/null); rc=$?
  if [ "$rc" != "$want" ]; then echo "FAIL: ridgedem $* exited $rc, expected $want"; fail=1; fi
  local n; n=$(printf '%s' "$err" | grep -c '' || true)
  if [ "$n" -gt "$maxlines" ]; then echo "FAIL: ridgedem $* printed $n stderr lines: $err"; fail=1; fi
}
check 0 0 --version
check 0 0 --help
check 0 0 info
check 2 1 frobnicate
check 2 1 --frobnicate
check 2 1 info --frobnicate
check 2 1
"$exe" --version | grep -q '^ridgedem [0-9]' || { echo "FAIL: --version output"; fail=1; }
"$exe" info | grep -q 'openmp' || { echo "FAIL: info lacks openmp"; fail=1; }
[ $fail = 0 ] && echo "cli_usage: 9 passed, 0 failed"
exit $fail
