#!/usr/bin/env bash
# Rung `smoke` — every case ships runnable: for each cases/*/case.toml and cases/*/*/case.toml, `info --json`
# resolves it (scene built, stable step), `run` takes STEPS steps (every step in the series, first and last
# snapshot) and writes a complete result that `export` reads back with finite values, `scale --lambda 4` writes
# its twin and `info --json` accepts that twin. A case folder without README.md fails.
# Mode "quick" (label smoke, well under a minute on 2 cores): a [ridging] floe of more than BIG cells (estimated
# from the case as L W / (0.866 d^2), the area of a hexagonal cell of spacing d) is shortened along x to about BIG
# cells for every check (same cell size, material and keys, so the same lattice and stable-step bound, up to the
# floe's extent); building the lab S4 floe as shipped takes 25 s here, full S4 70 s. Mode "full" (label long):
# every case as shipped, info only.
# Usage: smoke.sh RIDGEDEM_EXE SOURCE_DIR [quick|full]
set -u
exe="$1"; src="$2"; mode="${3:-quick}"
STEPS=3
BIG=800
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0; n=0
ok() { n=$((n+1)); }
bad() { echo "FAIL: $*"; fail=1; }
json_field() {  # json_field FILE KEY -> the number or string value of "KEY" in a one-line JSON object
  sed -n "s/.*\"$2\": \\(\"[^\"]*\"\\|[^,}]*\\).*/\\1/p" "$1"
}
finite_file() {  # no nan/inf anywhere in a text file
  ! grep -qiE '(^|[^a-z])(-?nan|-?inf)([^a-z]|$)' "$1"
}

cd "$src" || exit 1
shopt -s nullglob
cases=(cases/*/case.toml cases/*/*/case.toml)
[ ${#cases[@]} -gt 0 ] || { echo "FAIL: no cases found under $src/cases"; exit 1; }
ridging_key() {  # ridging_key CASE KEY DEFAULT -> the number given in [ridging] (first match), or DEFAULT
  awk -v k="$2" -v def="$3" '/^\[/ { sec = $0 } sec == "[ridging]" && $1 == k && $2 == "=" { print $3; found = 1; exit }
                             END { if (!found) print def }' "$1"
}
shrink() {  # shrink CASE -> --set arguments that cut a large ridging floe to about BIG cells (none otherwise)
  local h L W r
  h=$(ridging_key "$1" h ""); [ -n "$h" ] || return 0
  L=$(ridging_key "$1" floe_length 0); W=$(ridging_key "$1" floe_width 0); r=$(ridging_key "$1" cell_size_ratio 1.5)
  awk -v h="$h" -v L="$L" -v W="$W" -v r="$r" -v big="$BIG" 'BEGIN { d = r * h; n = L * W / (0.866 * d * d)
    if (n > big) printf "--set ridging.floe_length=%.6g", big * 0.866 * d * d / W }'
}

for c in "${cases[@]}"; do
  d=$(dirname "$c"); tag=$(echo "$d" | tr '/' '_')
  [ -f "$d/README.md" ] && ok || bad "$d has no README.md"
  if [ "$mode" = full ]; then
    if "$exe" info --json "$c" > "$tmp/$tag.json" 2> "$tmp/err"; then ok; else bad "info $c: $(cat "$tmp/err")"; fi
    continue
  fi
  read -r -a cut <<< "$(shrink "$c")"
  if ! "$exe" info --json "$c" "${cut[@]}" > "$tmp/$tag.json" 2> "$tmp/err"; then bad "info $c ${cut[*]}: $(cat "$tmp/err")"; continue; fi
  ok
  dt=$(json_field "$tmp/$tag.json" dt)
  case "$dt" in ''|null) bad "info --json $c gave no dt: $(cat "$tmp/$tag.json")"; continue ;; esac
  if ! "$exe" scale "$c" --lambda 4 > "$tmp/$tag.scaled.toml" 2> "$tmp/err"; then bad "scale $c: $(cat "$tmp/err")"; continue; fi
  ok
  duration=$(awk -v dt="$dt" -v n="$STEPS" 'BEGIN { printf "%.17g", n * dt }')
  out="$tmp/$tag.h5"
  if ! "$exe" run "$c" "${cut[@]}" --out "$out" --set run.duration="$duration" --set output.series_interval=0 \
       --set output.snapshot_interval=0 --set output.checkpoint_wall_interval=0 > /dev/null 2> "$tmp/err"; then
    bad "run $c for $STEPS steps: $(tail -1 "$tmp/err")"; continue
  fi
  ok
  if ! "$exe" export "$out" --out "$tmp/$tag.export" > "$tmp/export.txt" 2> "$tmp/err"; then
    bad "export of the result of $c: $(cat "$tmp/err")"; continue
  fi
  rows=$(($(grep -c '' "$tmp/$tag.export/series.csv") - 1))
  [ "$rows" -eq $((STEPS + 1)) ] && ok || bad "$c: $rows series rows, expected $((STEPS + 1))"
  grep -q "snapshot 1 of 2" "$tmp/export.txt" && ok || bad "$c: the result has not 2 snapshots: $(cat "$tmp/export.txt")"
  for f in "$tmp/$tag.export"/series.csv "$tmp/$tag.export"/*.dat; do
    finite_file "$f" && ok || bad "$c: non-finite values in $(basename "$f")"
  done
  # The twin's floe is 4x longer in metres: the same cut, scaled.
  read -r -a cut4 <<< "$(for a in "${cut[@]}"; do [ "$a" = --set ] && echo -n "--set " || awk -v a="$a" 'BEGIN { split(a, p, "="); printf "%s=%.6g ", p[1], 4 * p[2] }'; done)"
  if "$exe" info --json "$tmp/$tag.scaled.toml" "${cut4[@]}" > /dev/null 2> "$tmp/err"; then ok; else bad "info on the lambda = 4 twin of $c: $(cat "$tmp/err")"; fi
done
[ $fail = 0 ] && echo "smoke ($mode): ${#cases[@]} cases, $n checks passed, 0 failed"
exit $fail
