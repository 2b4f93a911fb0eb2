# validation/campaign/config/accuracy-speed.yaml — the runs behind validation/accuracy-speed/ (scripts/accuracy-speed):
# knobs of the step on the reference scene cases/mini (S1 material, h = 0.095 m, 1.5 m ridge length = 2.2 flexural
# lengths l_c = 0.68 m, pushed 1.6 m at 0.2 m/s; why this scene: validation/accuracy-speed/README.md), paired seeds
# 1-3 (the same tessellation and edge for every knob of a seed). Knobs (run.dt = "auto" = dt_safety x the spectral
# estimate, 0.85 x the linear limit since c65f137; the first results, README.md, were made at 0.9 x): ref 0.5 (the
# reference), half 0.25 (the reference's own convergence check: half its step), auto 0.8 (the default), f1.0, and
# bound (run.stable_step = "bound": the auto step before the spectral estimate, 0.8 x the lattice bound, about
# 0.42 x the linear limit).
name: accuracy-speed
fidelities:
  paper: []
threads_by_scale: {lab: 1, full: 1}
chunk_wall_s: 2400
figure_data_dir: null
runs:
  ref-s1: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 1, set_opts: ["run.dt_safety=0.5"], fidelity: paper, delta_end: 1.6}
  ref-s2: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 2, set_opts: ["run.dt_safety=0.5"], fidelity: paper, delta_end: 1.6}
  ref-s3: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 3, set_opts: ["run.dt_safety=0.5"], fidelity: paper, delta_end: 1.6}
  half-s1: {set: half, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 1, set_opts: ["run.dt_safety=0.25"], fidelity: paper, delta_end: 1.6}
  half-s2: {set: half, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 2, set_opts: ["run.dt_safety=0.25"], fidelity: paper, delta_end: 1.6}
  half-s3: {set: half, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 3, set_opts: ["run.dt_safety=0.25"], fidelity: paper, delta_end: 1.6}
  auto-s1: {set: auto, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 1, set_opts: [], fidelity: paper, delta_end: 1.6}
  auto-s2: {set: auto, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 2, set_opts: [], fidelity: paper, delta_end: 1.6}
  auto-s3: {set: auto, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 3, set_opts: [], fidelity: paper, delta_end: 1.6}
  f1.0-s1: {set: f1.0, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 1, set_opts: ["run.dt_safety=1.0"], fidelity: paper, delta_end: 1.6}
  f1.0-s2: {set: f1.0, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 2, set_opts: ["run.dt_safety=1.0"], fidelity: paper, delta_end: 1.6}
  f1.0-s3: {set: f1.0, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 3, set_opts: ["run.dt_safety=1.0"], fidelity: paper, delta_end: 1.6}
  bound-s1: {set: bound, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 1, set_opts: ["run.stable_step=bound"], fidelity: paper, delta_end: 1.6}
  bound-s2: {set: bound, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 2, set_opts: ["run.stable_step=bound"], fidelity: paper, delta_end: 1.6}
  bound-s3: {set: bound, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 3, set_opts: ["run.stable_step=bound"], fidelity: paper, delta_end: 1.6}
