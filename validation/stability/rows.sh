# validation/stability/rows.sh — the rows of the stability map, sourced by measure and estimate (not run).
# One row per line: set|parameter|value|window|source|--set overrides (space separated, no spaces inside a value)
#   window: the probes' simulated time [s] (README.md "The window": 0.3 s at lab scale, 1 s at full scale)
#   source: a case file (relative to the repository root), or pile:NAME = the checkpoint out/pile-NAME.h5 that
#   make-pile writes (probes continue that one state, scripts/critical-step --from).
# The reduced scenes (why they stand for the full floe: README.md "Reduced scenes"):
#   lab S1-S3: a 4 m x 2 m floe (the cases: 20 m x 6 m), same h, cell size, material and push;
#   lab S4:    2 m x 1 m (S4's cells are 0.072 m: 4x the cells of S1 per area, and a 5x smaller step);
#   full S1:   40 m x 20 m (the case: 200 m x 60 m), full S4: 20 m x 10 m.
# Map rows use the reduced lab scene with the floe front touching the rigid floe (ridging.initial_gap_ratio = 0)
# so that the push loads contacts within the window (the contact panels need them).
RED_LAB="ridging.floe_length=4.0 ridging.floe_width=2.0"
RED_LAB4="ridging.floe_length=2.0 ridging.floe_width=1.0"
RED_FULL1="ridging.floe_length=40.0 ridging.floe_width=20.0"
RED_FULL4="ridging.floe_length=20.0 ridging.floe_width=10.0"
TOUCH="ridging.initial_gap_ratio=0.0"

# contact.stiffness "auto" = E / (cell_size_ratio h) (lib/MODEL.md §4.3): the factor rows give it explicitly
kv() { awk -v f="$1" -v E="$2" -v r="$3" -v h="$4" 'BEGIN { printf "%.6g", f * E / (r * h) }'; }

rows() {
  local s1=cases/lab/S1/case.toml s4=cases/lab/S4/case.toml
  # ---- 2. the cases' limits (intact floe at the start; the pile rows continue a rubble pile). The window: 0.3 s
  # at lab scale; the 0.1 s rows (the window of the first measurements) show what a short window overestimates.
  local w
  for w in 0.1 0.3; do
    echo "S1|case|lab|$w|$s1|"
    echo "S1|case|lab-reduced|$w|$s1|$RED_LAB"
    echo "S1|case|lab-reduced-touch|$w|$s1|$RED_LAB $TOUCH"
    echo "S2|case|lab|$w|cases/lab/S2/case.toml|"
    echo "S3|case|lab-reduced|$w|cases/lab/S3/case.toml|$RED_LAB"
    echo "S4|case|lab-reduced|$w|$s4|$RED_LAB4"
    echo "S1|case|pile|$w|pile:S1|"
    echo "S4|case|pile|$w|pile:S4|"
  done
  echo "S1|case|lab-reduced|1.0|$s1|$RED_LAB"
  # the tessellation's scatter: the reduced S1 scene with two other seeds (another random floe, same statistics)
  echo "S1|case|lab-reduced-seed2|0.3|$s1|$RED_LAB run.seed=2"
  echo "S1|case|lab-reduced-seed3|0.3|$s1|$RED_LAB run.seed=3"
  # full scale (lambda = 10): steps sqrt(10) x the lab's, so the window is 1 s (~1000-1300 steps at the limit; the
  # lab's 0.3 s is ~1150 steps at S1's limit). Over 0.1 s full S1 read stable up to 1.6e-2 s (6 steps).
  echo "S1|case|full-reduced|1.0|cases/full/S1/case.toml|$RED_FULL1"
  echo "S4|case|full-reduced|1.0|cases/full/S4/case.toml|$RED_FULL4"
  # ---- 3. the map: one parameter at a time around S1 and S4 (reduced lab scene, front touching)
  local set file red h E
  for set in S1 S4; do
    if [ $set = S1 ]; then file=$s1 red=$RED_LAB h=0.095 E=27e6; else file=$s4 red=$RED_LAB4 h=0.048 E=368e6; fi
    for z in 0.0 0.25 0.75 1.5; do echo "$set|damping_ratio|$z|0.3|$file|$red $TOUCH ice.damping_ratio=$z"; done
    for f in 0.1 0.3 1 3 10; do
      echo "$set|contact_stiffness_factor|$f|0.3|$file|$red $TOUCH contact.stiffness=$(kv $f $E 1.5 $h)"
    done
    for r in 1.0 1.5 2.0 3.0; do echo "$set|cell_size_ratio|$r|0.3|$file|$red $TOUCH ridging.cell_size_ratio=$r"; done
  done
  for set in S1 S4; do
    if [ $set = S1 ]; then file=$s1 red=$RED_LAB h=0.095; else file=$s4 red=$RED_LAB4 h=0.048; fi
    # E of the four sets (24, 27, 64, 368 MPa) on this set's geometry; k_V = "auto" follows E
    for e in 24e6 27e6 64e6 368e6; do echo "$set|E|$e|0.3|$file|$red $TOUCH ice.E=$e"; done
    for zc in 0.0 0.3 1.0; do echo "$set|contact_damping_ratio|$zc|0.3|$file|$red $TOUCH contact.damping_ratio=$zc"; done
  done
  # contact stiffness on a rubble pile (the intact floe's contacts at the touching front carry too little area to
  # matter): S1 piles made with k_V x3 and x10 (make-pile S1 --set contact.stiffness=... --name S1-k3 / S1-k10)
  echo "S1|contact_stiffness_factor_pile|1|0.3|pile:S1|"
  echo "S1|contact_stiffness_factor_pile|3|0.3|pile:S1-k3|"
  echo "S1|contact_stiffness_factor_pile|10|0.3|pile:S1-k10|"
  # ---- the expensive cases last: the whole lab floes of S3 and S4, the whole full-scale S1 floe
  echo "S3|case|lab|0.3|cases/lab/S3/case.toml|"
  echo "S1|case|full|1.0|cases/full/S1/case.toml|"
  echo "S4|case|lab|0.3|$s4|"
}
