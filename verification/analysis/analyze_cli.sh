#!/usr/bin/env bash
# Rung `analysis` — `ridgedem analyze` end to end: CSV force records in, CSV/JSON out with units, provenance
# (seeds, commits) carried through; bad input refused with one line (exit 1) and bad usage with exit 2.
set -u
exe="$1"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fail=0; pass=0
ok() { if "$@"; then pass=$((pass+1)); else echo "FAIL: $*"; fail=1; fi; }
expect() {  # expect <rc> <stderr substring> args...
  local want=$1 msg=$2; shift 2
  local err rc
  err=$("$exe" analyze "$@" 2>&1 >/dev/null); rc=$?
  if [ "$rc" != "$want" ]; then echo "FAIL: analyze $* exited $rc, expected $want ($err)"; fail=1; return; fi
  if [ "$(printf '%s' "$err" | grep -c '')" -gt 1 ]; then echo "FAIL: analyze $* printed several lines: $err"; fail=1; return; fi
  case "$err" in *"$msg"*) pass=$((pass+1)) ;; *) echo "FAIL: analyze $*: '$err' lacks '$msg'"; fail=1 ;; esac
}
rec() {  # rec <file> <set> <seed> <plateau>
  { echo "# ridgedem force record csv 1"; echo "# set = $2"; echo "# seed = $3"; echo "# commit = test$3"
    echo "# lambda = 1"; echo "# h = 0.095"; echo "# ridge_length = 6"
    echo "delta [m],F [N]"
    awk -v p="$4" -v s="$3" 'BEGIN{for(i=0;i<=500;i++){d=i*0.02; f=(d<4?p*d/4:p)+((i*7+s*13)%11-5); printf "%g,%g\n", d, f}}'
  } > "$1"
}
rec "$tmp/a1.csv" S1 1 100; rec "$tmp/a2.csv" S1 2 100; rec "$tmp/a3.csv" S1 3 100; rec "$tmp/b1.csv" S4 4 50
"$exe" analyze "$tmp"/a?.csv --out "$tmp/out" >/dev/null 2>&1; ok test $? = 0
for f in inputs.csv records.csv set_mean.csv intervals.csv phase.json phase.gp summary.json; do ok test -s "$tmp/out/$f"; done
ok grep -q '"delta_II": {"value": 4, "unit": "m"}' "$tmp/out/phase.json"
ok grep -q '"F_II": {"value": [0-9.]*, "unit": "N"}' "$tmp/out/phase.json"
ok grep -q 'a2.csv,S1,2,test2' "$tmp/out/inputs.csv"
ok grep -q '"seed": 3' "$tmp/out/summary.json"
"$exe" analyze "$tmp"/a?.csv --upscale --out "$tmp/up" >/dev/null 2>&1; ok grep -q '"delta_II": {"value": 40, "unit": "m"}' "$tmp/up/phase.json"
expect 1 "mixed sets" "$tmp/a1.csv" "$tmp/b1.csv" --out "$tmp/x"
{ echo "# ridgedem force record csv 1"; echo "delta [m],G [N]"; echo "0,1"; echo "1,2"; } > "$tmp/noF.csv"
expect 1 "missing series 'F'" "$tmp/noF.csv" --out "$tmp/x"
{ echo "# ridgedem force record csv 7"; echo "delta [m],F [N]"; echo "0,1"; } > "$tmp/v7.csv"
expect 1 "csv version 7" "$tmp/v7.csv" --out "$tmp/x"
printf '\211HDF\r\n\032\nnot really' > "$tmp/fake.h5"
expect 1 "not a readable HDF5 file" "$tmp/fake.h5" --out "$tmp/x"
expect 1 "need at least 3 runs" "$tmp/a1.csv" "$tmp/b1.csv" --thickness-ensemble --out "$tmp/x"
sed 's/^# lambda = 1$/# lambda = 10/' "$tmp/a3.csv" > "$tmp/fs3.csv"
expect 1 "different scales in one thickness ensemble" "$tmp/a1.csv" "$tmp/a2.csv" "$tmp/fs3.csv" --thickness-ensemble --out "$tmp/x"
expect 1 "repeats at different scales" "$tmp/a1.csv" "$tmp/fs3.csv" --out "$tmp/x"
expect 2 "missing --out" "$tmp/a1.csv"
expect 2 "missing RESULT" --out "$tmp/x"
expect 2 "'paper' or 'regression'" --synthetic bogus --out "$tmp/x"
expect 2 "needs a number" "$tmp/a1.csv" --out "$tmp/x" --lambda ten
expect 1 "initial_slope or relative_change" "$tmp/a1.csv" --out "$tmp/x" --phase-criterion steep
"$exe" analyze --synthetic regression --out "$tmp/reg" >/dev/null 2>&1; ok test $? = 0
"$exe" analyze "$tmp"/reg/*.csv --thickness-ensemble --phase-start 40 --out "$tmp/th" >/dev/null 2>&1; ok test $? = 0
ok grep -q '"verdict": "power-law exponent' "$tmp/th/thickness_fit.json"
ok grep -q '"synthetic": true' "$tmp/th/thickness_fit.json"
ok test "$(wc -l < "$tmp/th/fit_row.csv")" = 2
[ $fail = 0 ] && echo "analyze_cli: $pass passed, 0 failed"
exit $fail
