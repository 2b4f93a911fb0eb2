#!/usr/bin/env bash
# Rung `io` — the `ridgedem run` command line: a refused case exits 1 with one line naming the key and writes
# nothing; SIGINT during a run writes a checkpoint, leaves no result and exits 1; --resume completes it; a
# completed run writes RESULT.h5 and RESULT.xdmf; `info CASE` prints the resolved case and the cost.
set -u
exe="$1"; src="$2"
dir=$(mktemp -d); trap 'rm -rf "$dir"' EXIT
fail=0; n=0
ok() { n=$((n+1)); }
bad() { echo "FAIL: $*"; fail=1; }
case_file="$src/cases/floating-block/case.toml"

# 1. refused case: exit 1, one stderr line naming the key, nothing written
err=$("$exe" run "$case_file" --out "$dir/r.h5" --set run.dtt=1 2>&1 >/dev/null); rc=$?
[ $rc = 1 ] && ok || bad "refused case exited $rc"
[ "$(printf '%s\n' "$err" | grep -c '')" = 1 ] && ok || bad "refused case printed: $err"
printf '%s' "$err" | grep -q 'run.dtt' && printf '%s' "$err" | grep -q 'did you mean run.dt' && ok || bad "message: $err"
[ -z "$(ls -A "$dir")" ] && ok || bad "refused case wrote: $(ls "$dir")"

# 2. SIGINT: long run interrupted -> checkpoint, .part, no result, exit 1
"$exe" run "$case_file" --out "$dir/r.h5" --set run.duration=100000 --quiet 2>"$dir/err.txt" &
pid=$!
for _ in $(seq 50); do [ -f "$dir/r.h5.part" ] && break; sleep 0.1; done
sleep 0.3
kill -INT $pid; wait $pid; rc=$?
[ $rc = 1 ] && ok || bad "interrupted run exited $rc"
grep -q 'interrupted at t =' "$dir/err.txt" && ok || bad "interrupt message: $(cat "$dir/err.txt")"
[ -f "$dir/r.checkpoint.h5" ] && ok || bad "no checkpoint after SIGINT"
[ ! -e "$dir/r.h5" ] && ok || bad "result written by an interrupted run"

# 3. resume (shortened duration: ends at once) completes it
"$exe" run "$case_file" --out "$dir/r.h5" --resume "$dir/r.checkpoint.h5" --set run.duration=0.001 --quiet; rc=$?
[ $rc = 0 ] && ok || bad "resume exited $rc"
[ -f "$dir/r.h5" ] && [ -f "$dir/r.xdmf" ] && [ ! -e "$dir/r.h5.part" ] && ok || bad "after resume: $(ls "$dir")"

# 4. a short complete run and info
"$exe" run "$case_file" --out "$dir/s.h5" --set run.duration=0.05 | grep -q 'wrote' && ok || bad "run summary"
[ -f "$dir/s.h5" ] && ok || bad "short run wrote no result"
"$exe" info "$case_file" >"$dir/info.txt"; rc=$?
[ $rc = 0 ] && ok || bad "info CASE exited $rc"
for pat in 'hdf5' 'toml++' 'cgal' 'gsl' 'duration = 5.0' 'mass 930' 'draft' 'stable step estimate' 'expected cost'; do
  grep -q -- "$pat" "$dir/info.txt" && ok || bad "info lacks '$pat'"
done
"$exe" schema --markdown | grep -q '| `duration` | number | \*\*required\*\*' && ok || bad "schema --markdown"
[ $fail = 0 ] && echo "cli_run: $n passed, 0 failed"
exit $fail
