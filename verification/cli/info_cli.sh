#!/usr/bin/env bash
# Claim: `ridgedem info CASE` never overflows a count (run.duration = 1e300 prints a finite, positive number of
# steps and rows, never a negative one); a directory given as the case is refused in one line saying it is a
# directory (exit 1); `info CASE --json` prints exactly one JSON object with particles, beams, dt, dt_origin,
# steps, duration, threads and cost_core_seconds, and its dt is the step the text output reports; info names the
# run.fidelity in force and each key it replaced (text and --json), and refuses an unknown one by name; the key
# tables of cases/README.md are `ridgedem schema --markdown` verbatim. The cost coefficients: without a calibration
# file for this machine the first `info` calibrates in-process and stores the entry, the next reads it from the
# file (named in the output), an entry made by another build (commit) is calibrated again and replaced; --json
# carries the particle-steps by kind and the coefficients' source; a malformed
# calibration file is refused in one line naming the key (exit 1).
# Usage: info_cli.sh RIDGEDEM_EXE SOURCE_DIR
set -u
exe="$1"; src="$2"
case_file="$src/cases/floating-block/case.toml"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
export XDG_CACHE_HOME="$tmp/cache"  # the calibration file of this test, not the user's
export RIDGEDEM_CALIBRATION_MAX_LOAD=1  # store the in-process calibration although other tests run beside this one
fail=0; n=0
ok() { n=$((n+1)); }
bad() { echo "FAIL: $*"; fail=1; }

"$exe" info "$case_file" --set run.duration=1e300 > "$tmp/info" 2> "$tmp/err" && ok || bad "info with duration 1e300: $(cat "$tmp/err")"
grep -q -- '-[0-9]\{6,\}' "$tmp/info" && bad "a negative count: $(grep -- '-[0-9]\{6,\}' "$tmp/info")" || ok
grep -q '^expected cost: 1\.000e+303 steps' "$tmp/info" && ok || bad "steps for 1e300 s at dt = 1e-3: $(grep 'expected cost' "$tmp/info")"
grep -q '^output: 1\.000e+302 series rows' "$tmp/info" && ok || bad "rows for 1e300 s: $(grep '^output' "$tmp/info")"
grep -q 'coefficients: .*calibrated in-process.*stored in '"$tmp/cache/ridgedem/cost.toml" "$tmp/info" && ok \
  || bad "no in-process calibration stored: $(grep 'coefficients' "$tmp/info")"
[ -f "$tmp/cache/ridgedem/cost.toml" ] && ok || bad "no calibration file written"
"$exe" info "$case_file" > "$tmp/info2" 2>&1
grep -q "coefficients: .*from $tmp/cache/ridgedem/cost.toml" "$tmp/info2" && ok \
  || bad "the second info does not read the calibration file: $(grep 'coefficients' "$tmp/info2")"
# An entry of another build (commit) is not used: info calibrates again, says so, and replaces it.
sed 's/^commit = .*/commit = "0000000other"/' "$tmp/cache/ridgedem/cost.toml" > "$tmp/other.toml"
"$exe" info "$case_file" --calibration "$tmp/other.toml" > "$tmp/info3" 2>&1
grep -q 'coefficients: .*calibrated in-process.*the stored one was of commit 0000000other' "$tmp/info3" && ok \
  || bad "a calibration of another build was used: $(grep 'coefficients' "$tmp/info3")"
grep -q '0000000other' "$tmp/other.toml" && bad "the other build's entry was not replaced" || ok
sed 's/^contact_us = .*//' "$tmp/cache/ridgedem/cost.toml" > "$tmp/bad.toml"
"$exe" info "$case_file" --calibration "$tmp/bad.toml" > /dev/null 2> "$tmp/err"; rc=$?
[ "$rc" = 1 ] && ok || bad "a malformed calibration file: exit $rc, expected 1"
grep -q 'calibration\[0\]\.contact_us' "$tmp/err" && [ "$(grep -c '' "$tmp/err")" -le 1 ] && ok \
  || bad "a malformed calibration file is not refused in one line naming the key: $(cat "$tmp/err")"

"$exe" info "$src/cases/floating-block" > /dev/null 2> "$tmp/err"; rc=$?
[ "$rc" = 1 ] && ok || bad "info DIR exited $rc, expected 1"
[ "$(grep -c '' "$tmp/err")" -le 1 ] && ok || bad "info DIR printed more than one line: $(cat "$tmp/err")"
grep -q 'is a directory' "$tmp/err" && ok || bad "info DIR does not say it is a directory: $(cat "$tmp/err")"

"$exe" info "$case_file" --json > "$tmp/json" 2> "$tmp/err" && ok || bad "info --json: $(cat "$tmp/err")"
[ "$(grep -c '' "$tmp/json")" = 1 ] && ok || bad "info --json printed more than one line"
for k in particles beams dt dt_origin steps duration threads cost_core_seconds wall_seconds particle_steps_intact \
         particle_steps_rubble contact_steps particle_steps_kinematic cost_source timed_steps_wall_seconds; do
  grep -q "\"$k\": " "$tmp/json" && ok || bad "info --json lacks $k: $(cat "$tmp/json")"
done
if command -v python3 > /dev/null; then
  python3 -c 'import json,sys; o=json.load(open(sys.argv[1])); assert o["particles"] == 1 and o["dt"] == 1e-3 and o["dt_origin"] == "user" and o["steps"] == 5000 and o["particle_steps_rubble"] == 5000 and o["particle_steps_intact"] == 0 and o["cost_source"] == "file"' "$tmp/json" \
    && ok || bad "info --json is not the expected JSON object: $(cat "$tmp/json")"
fi
"$exe" info "$case_file" --json --set run.dt=auto > "$tmp/json" 2>&1 && ok || bad "info --json with dt auto"
grep -q '"dt_origin": "auto: ' "$tmp/json" && ok || bad "dt_origin of an auto step: $(cat "$tmp/json")"
"$exe" info "$case_file" --set run.dt=auto > "$tmp/info" 2>&1
dt_text=$(sed -n 's/^time step dt = \([^ ]*\) s.*/\1/p' "$tmp/info")
dt_json=$(sed -n 's/.*"dt": \([^,]*\),.*/\1/p' "$tmp/json")
awk -v a="$dt_text" -v b="$dt_json" 'BEGIN { exit !(a > 0 && (a - b) * (a - b) <= 1e-12 * b * b) }' && ok \
  || bad "text dt $dt_text and JSON dt $dt_json differ"  # the text prints 6 significant digits
"$exe" info --json > /dev/null 2>&1; rc=$?
[ "$rc" = 2 ] && ok || bad "info --json without a case exited $rc, expected 2"

# run.fidelity: info names the preset in force and each key it replaced, in the text and in --json; an unknown
# name is refused naming run.fidelity and the allowed words.
"$exe" info "$case_file" > "$tmp/info" 2>&1 && ok || bad "info: $(cat "$tmp/info")"
grep -q '^run.fidelity = "paper"' "$tmp/info" && ok || bad "info does not name the default fidelity"
"$exe" info "$case_file" --set run.fidelity=fast > "$tmp/info" 2>&1 && ok || bad "info fast: $(cat "$tmp/info")"
grep -q '^run.fidelity = "fast"' "$tmp/info" && ok || bad "info does not name run.fidelity = fast"
grep -q '^  run.dt = "auto"  from run.fidelity = fast (the case gives 0.001): ' "$tmp/info" && ok \
  || bad "info does not list run.dt as replaced by fast: $(sed -n '/# ---- fidelity/,/^$/p' "$tmp/info")"
grep -q '^dt = "auto"  # \[s\] from run.fidelity = fast (the case gives 0.001); auto: ' "$tmp/info" && ok \
  || bad "the resolved run.dt does not say it came from the fidelity: $(grep '^dt = ' "$tmp/info")"
"$exe" info "$case_file" --json --set run.fidelity=fast > "$tmp/json" 2>&1 && ok || bad "info --json fast"
if command -v python3 > /dev/null; then
  python3 -c 'import json,sys; o=json.load(open(sys.argv[1])); c=o["fidelity_changes"]; assert o["fidelity"] == "fast" and [x["key"] for x in c] == ["run.dt", "run.damping_velocity", "water.drag_interval"] and c[0]["was"] == "0.001" and c[0]["was_from"] == "case" and o["fidelity_kept"] == [] and o["dt_origin"].startswith("from run.fidelity = fast")' "$tmp/json" \
    && ok || bad "info --json does not report the fidelity: $(cat "$tmp/json")"
fi
"$exe" info "$case_file" --set run.fidelity=slow > /dev/null 2> "$tmp/err"; rc=$?
[ "$rc" = 1 ] && ok || bad "run.fidelity = slow exited $rc, expected 1"
grep -q 'run.fidelity.*slow.*paper.*fast' "$tmp/err" && ok || bad "the refusal does not name the key, value and words: $(cat "$tmp/err")"

# cases/README.md's key tables are the generated truth: everything after its "## Keys" heading.
"$exe" schema --markdown > "$tmp/schema.md"
sed -n '/^## Keys$/,$p' "$src/cases/README.md" | tail -n +3 | diff -q - "$tmp/schema.md" > /dev/null && ok \
  || bad "cases/README.md's key tables differ from \`ridgedem schema --markdown\` (regenerate them)"

[ $fail = 0 ] && echo "info_cli: $n passed, 0 failed"
exit $fail
