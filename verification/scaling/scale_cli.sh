#!/usr/bin/env bash
# Claim: `ridgedem scale cases/lab/S1/case.toml --lambda 10` succeeds, writes a full case with its header
# (source, lambda, command), case.lambda = 10, derived values as numbers, and `ridgedem info` accepts the output;
# a scaled fixed dt above the stable-step estimate is refused with exit 1 and a one-line error suggesting
# run.dt = "auto"; a bad --lambda is a usage error (exit 2).
# Usage: scale_cli.sh RIDGEDEM_EXE SOURCE_DIR
set -u
exe="$1"; src="$2"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0; n=0
ok() { n=$((n+1)); }
bad() { echo "FAIL: $*"; fail=1; }

if "$exe" scale "$src/cases/lab/S1/case.toml" --lambda 10 > "$tmp/full.toml" 2> "$tmp/err"; then ok; else bad "scale S1 --lambda 10 exited $?: $(cat "$tmp/err")"; fi
grep -q '^# source: .*cases/lab/S1/case.toml' "$tmp/full.toml" && ok || bad "header lacks the source"
grep -q '^# command: ridgedem scale .* --lambda 10' "$tmp/full.toml" && ok || bad "header lacks the command"
grep -q '^lambda = 10.0' "$tmp/full.toml" && ok || bad "case.lambda is not 10"
grep -q '^h = 0.95' "$tmp/full.toml" && ok || bad "ridging.h is not 0.95"
grep -q '^G_f = [0-9]' "$tmp/full.toml" && ok || bad "ice.G_f is not written as a number"
grep -q '^a_ref = "auto"' "$tmp/full.toml" && ok || bad "contact.a_ref is not kept as \"auto\""
if "$exe" info "$tmp/full.toml" > "$tmp/info" 2> "$tmp/err"; then ok; else bad "info on the scaled case exited $?: $(cat "$tmp/err")"; fi
grep -q 'Froude number' "$tmp/info" && ok || bad "info prints no Froude number"

# Too large a fixed step after scaling: refused (exit 1, one line, suggests auto).
"$exe" scale "$src/cases/demo/case.toml" --lambda 4 --set run.dt=0.5 > /dev/null 2> "$tmp/err"; rc=$?
[ "$rc" = 1 ] && ok || bad "scale with a too-large dt exited $rc, expected 1"
[ "$(grep -c '' "$tmp/err")" -le 1 ] && ok || bad "refusal printed more than one line: $(cat "$tmp/err")"
grep -q 'run.dt = "auto"' "$tmp/err" && ok || bad "refusal does not suggest run.dt = \"auto\": $(cat "$tmp/err")"

"$exe" scale "$src/cases/demo/case.toml" --lambda -1 > /dev/null 2>&1; rc=$?
[ "$rc" = 2 ] && ok || bad "--lambda -1 exited $rc, expected 2"
"$exe" scale "$src/cases/demo/case.toml" > /dev/null 2>&1; rc=$?
[ "$rc" = 2 ] && ok || bad "missing --lambda exited $rc, expected 2"

[ $fail = 0 ] && echo "scale_cli: $n passed, 0 failed"
exit $fail
