#!/usr/bin/env bash
# Rung `io` — the `ridgedem run` command line: a refused case exits 1 with one line naming the key and writes
# nothing; SIGINT during a run writes a checkpoint, leaves no result and exits 3; the printed continue line
# finishes the run at its original end; a wall budget stops a chunk with exit 3; bad paths and thread counts are
# refused at the start; a completed run writes RESULT.h5 and RESULT.xdmf; `info CASE` prints the resolved case.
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

# 2. SIGINT: long run interrupted -> checkpoint, no result, exit 3; a resume may not end before the time reached
"$exe" run "$case_file" --out "$dir/r.h5" --set run.duration=100000 --quiet 2>"$dir/err.txt" &
pid=$!
sleep 1.5
kill -INT $pid; wait $pid; rc=$?
[ $rc = 3 ] && ok || bad "interrupted run exited $rc"
grep -q 'interrupted at t =' "$dir/err.txt" && ok || bad "interrupt message: $(cat "$dir/err.txt")"
[ -f "$dir/r.checkpoint.h5" ] && ok || bad "no checkpoint after SIGINT"
[ ! -e "$dir/r.h5" ] && [ ! -e "$dir/r.h5.part" ] && ok || bad "files of an interrupted run: $(ls "$dir")"
"$exe" run --resume "$dir/r.checkpoint.h5" --set run.duration=1e-9 --quiet 2>"$dir/err2.txt"; rc=$?
[ $rc = 1 ] && grep -q 'run.duration' "$dir/err2.txt" && ok || bad "shortened resume exited $rc: $(cat "$dir/err2.txt")"
rm -f "$dir/r.checkpoint.h5"

# 3. the printed "continue with" line, followed verbatim, continues the run (with the first chunk's --set
#    overrides, carried by the checkpoint) to its original end; a wall budget stops a chunk with exit 3
"$exe" run "$case_file" --out "$dir/c.h5" --set run.duration=0.2 --set output.series_interval=0.05 \
  --interrupt-after-steps 30 --quiet 2>"$dir/err3.txt"; rc=$?
[ $rc = 3 ] && ok || bad "test-hook stop exited $rc"
cont=$(sed -n 's/.*continue with: //p' "$dir/err3.txt")
[ -n "$cont" ] && ok || bad "no continue line: $(cat "$dir/err3.txt")"
summary=$(eval "${cont/ridgedem/\"\$exe\"}"); rc=$?
[ $rc = 0 ] && [ -f "$dir/c.h5" ] && [ ! -e "$dir/c.checkpoint.h5" ] && ok || bad "continue line exited $rc: $(ls "$dir")"
printf '%s' "$summary" | grep -q '(t = 0.2 s' && ok || bad "continued run did not reach its end: $summary"
"$exe" run "$case_file" --out "$dir/b.h5" --set run.duration=100000 --wall-budget 0.5 --quiet 2>"$dir/err4.txt"; rc=$?
[ $rc = 3 ] && grep -q 'wall budget' "$dir/err4.txt" && [ -f "$dir/b.checkpoint.h5" ] && ok || bad "wall budget: rc $rc $(cat "$dir/err4.txt")"
rm -f "$dir/b.checkpoint.h5"

# 3b. paths refused at the start: the case file as --out (left intact), a directory as --out
cp "$case_file" "$dir/case.toml"
"$exe" run "$dir/case.toml" --out "$dir/case.toml" --quiet 2>/dev/null; rc=$?
[ $rc = 1 ] && cmp -s "$case_file" "$dir/case.toml" && ok || bad "--out = case: rc $rc"
mkdir "$dir/sub"
"$exe" run "$case_file" --out "$dir/sub" --set run.duration=0.01 --quiet 2>/dev/null; rc=$?
[ $rc = 1 ] && [ -z "$(ls -A "$dir/sub")" ] && ok || bad "--out = directory: rc $rc"
"$exe" run "$case_file" --out "$dir/t.h5" --threads 0 --set run.duration=0.01 --quiet; rc=$?
[ $rc = 0 ] && ok || bad "--threads 0 (all cores) exited $rc"
"$exe" run "$case_file" --out "$dir/t.h5" --threads 5000 --quiet 2>"$dir/err5.txt"; rc=$?
[ $rc = 1 ] && grep -q -- '--threads' "$dir/err5.txt" && ok || bad "--threads 5000: rc $rc"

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
