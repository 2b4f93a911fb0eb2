# validation/campaign/config/accuracy-speed.yaml — the runs behind validation/accuracy-speed/ (scripts/accuracy-speed):
# knobs of the step and of the contact torque on the reference scene cases/mini (S1 material, h = 0.095 m, 1.5 m
# ridge length = 2.2 flexural lengths l_c = 0.68 m, pushed 1.6 m at 0.2 m/s; why this scene:
# validation/accuracy-speed/README.md), paired seeds 1-30 (the same tessellation and edge for every knob of a
# seed; 30 pairs because the paired differences of this chaotic pile scatter like unpaired ones and an interval
# inside s_ref/sqrt(5) needs n >~ 10 t^2). run.fidelity = "paper" (the centroid torque) unless a knob says
# otherwise; run.dt = "auto" = run.dt_safety x the spectral estimate (0.85 x the linear limit). Knobs: ref 0.5
# (the reference), half 0.25 (its own convergence check: half its step), auto 0.8 (the default), f1.0, and exact
# (contact.torque = "exact" at the reference's step: the torque option of issue 14); at the reference's step: v0.1 and
# v0.05 (ridging.velocity 0.1 and 0.05 m/s, the paper's push speed, against the reference's 0.2: the model has no
# added mass, so this tests the model's own speed dependence), linear (contact.law = "volume_linear"); and unpaired
# (paired: false — another cell size is another lattice), cs1.0 and cs2.0 (ridging.cell_size_ratio 1.0 and 2.0
# against 1.5; the model derives the beam sections, G_f per beam and k_V = E / l_c from the cells: lib/MODEL.md).
name: accuracy-speed
fidelities:
  paper: []
threads_by_scale: {lab: 1, full: 1}
chunk_wall_s: 2400
figure_data_dir: null
runs:
  ref-s1: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 1, set_opts: ["run.dt_safety=0.5"], fidelity: paper, delta_end: 1.6}
  half-s1: {set: half, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 1, set_opts: ["run.dt_safety=0.25"], fidelity: paper, delta_end: 1.6}
  auto-s1: {set: auto, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 1, set_opts: [], fidelity: paper, delta_end: 1.6}
  f1.0-s1: {set: f1.0, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 1, set_opts: ["run.dt_safety=1.0"], fidelity: paper, delta_end: 1.6}
  exact-s1: {set: exact, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 1, set_opts: ["run.dt_safety=0.5", "contact.torque=exact"], fidelity: paper, delta_end: 1.6}
  ref-s2: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 2, set_opts: ["run.dt_safety=0.5"], fidelity: paper, delta_end: 1.6}
  half-s2: {set: half, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 2, set_opts: ["run.dt_safety=0.25"], fidelity: paper, delta_end: 1.6}
  auto-s2: {set: auto, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 2, set_opts: [], fidelity: paper, delta_end: 1.6}
  f1.0-s2: {set: f1.0, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 2, set_opts: ["run.dt_safety=1.0"], fidelity: paper, delta_end: 1.6}
  exact-s2: {set: exact, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 2, set_opts: ["run.dt_safety=0.5", "contact.torque=exact"], fidelity: paper, delta_end: 1.6}
  ref-s3: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 3, set_opts: ["run.dt_safety=0.5"], fidelity: paper, delta_end: 1.6}
  half-s3: {set: half, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 3, set_opts: ["run.dt_safety=0.25"], fidelity: paper, delta_end: 1.6}
  auto-s3: {set: auto, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 3, set_opts: [], fidelity: paper, delta_end: 1.6}
  f1.0-s3: {set: f1.0, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 3, set_opts: ["run.dt_safety=1.0"], fidelity: paper, delta_end: 1.6}
  exact-s3: {set: exact, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 3, set_opts: ["run.dt_safety=0.5", "contact.torque=exact"], fidelity: paper, delta_end: 1.6}
  ref-s4: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 4, set_opts: ["run.dt_safety=0.5"], fidelity: paper, delta_end: 1.6}
  half-s4: {set: half, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 4, set_opts: ["run.dt_safety=0.25"], fidelity: paper, delta_end: 1.6}
  auto-s4: {set: auto, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 4, set_opts: [], fidelity: paper, delta_end: 1.6}
  f1.0-s4: {set: f1.0, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 4, set_opts: ["run.dt_safety=1.0"], fidelity: paper, delta_end: 1.6}
  exact-s4: {set: exact, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 4, set_opts: ["run.dt_safety=0.5", "contact.torque=exact"], fidelity: paper, delta_end: 1.6}
  ref-s5: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 5, set_opts: ["run.dt_safety=0.5"], fidelity: paper, delta_end: 1.6}
  half-s5: {set: half, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 5, set_opts: ["run.dt_safety=0.25"], fidelity: paper, delta_end: 1.6}
  auto-s5: {set: auto, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 5, set_opts: [], fidelity: paper, delta_end: 1.6}
  f1.0-s5: {set: f1.0, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 5, set_opts: ["run.dt_safety=1.0"], fidelity: paper, delta_end: 1.6}
  exact-s5: {set: exact, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 5, set_opts: ["run.dt_safety=0.5", "contact.torque=exact"], fidelity: paper, delta_end: 1.6}
  ref-s6: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 6, set_opts: ["run.dt_safety=0.5"], fidelity: paper, delta_end: 1.6}
  half-s6: {set: half, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 6, set_opts: ["run.dt_safety=0.25"], fidelity: paper, delta_end: 1.6}
  auto-s6: {set: auto, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 6, set_opts: [], fidelity: paper, delta_end: 1.6}
  f1.0-s6: {set: f1.0, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 6, set_opts: ["run.dt_safety=1.0"], fidelity: paper, delta_end: 1.6}
  exact-s6: {set: exact, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 6, set_opts: ["run.dt_safety=0.5", "contact.torque=exact"], fidelity: paper, delta_end: 1.6}
  ref-s7: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 7, set_opts: ["run.dt_safety=0.5"], fidelity: paper, delta_end: 1.6}
  half-s7: {set: half, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 7, set_opts: ["run.dt_safety=0.25"], fidelity: paper, delta_end: 1.6}
  auto-s7: {set: auto, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 7, set_opts: [], fidelity: paper, delta_end: 1.6}
  f1.0-s7: {set: f1.0, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 7, set_opts: ["run.dt_safety=1.0"], fidelity: paper, delta_end: 1.6}
  exact-s7: {set: exact, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 7, set_opts: ["run.dt_safety=0.5", "contact.torque=exact"], fidelity: paper, delta_end: 1.6}
  ref-s8: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 8, set_opts: ["run.dt_safety=0.5"], fidelity: paper, delta_end: 1.6}
  half-s8: {set: half, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 8, set_opts: ["run.dt_safety=0.25"], fidelity: paper, delta_end: 1.6}
  auto-s8: {set: auto, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 8, set_opts: [], fidelity: paper, delta_end: 1.6}
  f1.0-s8: {set: f1.0, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 8, set_opts: ["run.dt_safety=1.0"], fidelity: paper, delta_end: 1.6}
  exact-s8: {set: exact, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 8, set_opts: ["run.dt_safety=0.5", "contact.torque=exact"], fidelity: paper, delta_end: 1.6}
  ref-s9: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 9, set_opts: ["run.dt_safety=0.5"], fidelity: paper, delta_end: 1.6}
  half-s9: {set: half, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 9, set_opts: ["run.dt_safety=0.25"], fidelity: paper, delta_end: 1.6}
  auto-s9: {set: auto, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 9, set_opts: [], fidelity: paper, delta_end: 1.6}
  f1.0-s9: {set: f1.0, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 9, set_opts: ["run.dt_safety=1.0"], fidelity: paper, delta_end: 1.6}
  exact-s9: {set: exact, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 9, set_opts: ["run.dt_safety=0.5", "contact.torque=exact"], fidelity: paper, delta_end: 1.6}
  ref-s10: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 10, set_opts: ["run.dt_safety=0.5"], fidelity: paper, delta_end: 1.6}
  half-s10: {set: half, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 10, set_opts: ["run.dt_safety=0.25"], fidelity: paper, delta_end: 1.6}
  auto-s10: {set: auto, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 10, set_opts: [], fidelity: paper, delta_end: 1.6}
  f1.0-s10: {set: f1.0, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 10, set_opts: ["run.dt_safety=1.0"], fidelity: paper, delta_end: 1.6}
  exact-s10: {set: exact, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 10, set_opts: ["run.dt_safety=0.5", "contact.torque=exact"], fidelity: paper, delta_end: 1.6}
  ref-s11: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 11, set_opts: ["run.dt_safety=0.5"], fidelity: paper, delta_end: 1.6}
  half-s11: {set: half, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 11, set_opts: ["run.dt_safety=0.25"], fidelity: paper, delta_end: 1.6}
  auto-s11: {set: auto, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 11, set_opts: [], fidelity: paper, delta_end: 1.6}
  f1.0-s11: {set: f1.0, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 11, set_opts: ["run.dt_safety=1.0"], fidelity: paper, delta_end: 1.6}
  exact-s11: {set: exact, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 11, set_opts: ["run.dt_safety=0.5", "contact.torque=exact"], fidelity: paper, delta_end: 1.6}
  ref-s12: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 12, set_opts: ["run.dt_safety=0.5"], fidelity: paper, delta_end: 1.6}
  half-s12: {set: half, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 12, set_opts: ["run.dt_safety=0.25"], fidelity: paper, delta_end: 1.6}
  auto-s12: {set: auto, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 12, set_opts: [], fidelity: paper, delta_end: 1.6}
  f1.0-s12: {set: f1.0, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 12, set_opts: ["run.dt_safety=1.0"], fidelity: paper, delta_end: 1.6}
  exact-s12: {set: exact, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 12, set_opts: ["run.dt_safety=0.5", "contact.torque=exact"], fidelity: paper, delta_end: 1.6}
  ref-s13: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 13, set_opts: ["run.dt_safety=0.5"], fidelity: paper, delta_end: 1.6}
  half-s13: {set: half, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 13, set_opts: ["run.dt_safety=0.25"], fidelity: paper, delta_end: 1.6}
  auto-s13: {set: auto, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 13, set_opts: [], fidelity: paper, delta_end: 1.6}
  f1.0-s13: {set: f1.0, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 13, set_opts: ["run.dt_safety=1.0"], fidelity: paper, delta_end: 1.6}
  exact-s13: {set: exact, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 13, set_opts: ["run.dt_safety=0.5", "contact.torque=exact"], fidelity: paper, delta_end: 1.6}
  ref-s14: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 14, set_opts: ["run.dt_safety=0.5"], fidelity: paper, delta_end: 1.6}
  half-s14: {set: half, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 14, set_opts: ["run.dt_safety=0.25"], fidelity: paper, delta_end: 1.6}
  auto-s14: {set: auto, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 14, set_opts: [], fidelity: paper, delta_end: 1.6}
  f1.0-s14: {set: f1.0, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 14, set_opts: ["run.dt_safety=1.0"], fidelity: paper, delta_end: 1.6}
  exact-s14: {set: exact, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 14, set_opts: ["run.dt_safety=0.5", "contact.torque=exact"], fidelity: paper, delta_end: 1.6}
  ref-s15: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 15, set_opts: ["run.dt_safety=0.5"], fidelity: paper, delta_end: 1.6}
  half-s15: {set: half, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 15, set_opts: ["run.dt_safety=0.25"], fidelity: paper, delta_end: 1.6}
  auto-s15: {set: auto, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 15, set_opts: [], fidelity: paper, delta_end: 1.6}
  f1.0-s15: {set: f1.0, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 15, set_opts: ["run.dt_safety=1.0"], fidelity: paper, delta_end: 1.6}
  exact-s15: {set: exact, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 15, set_opts: ["run.dt_safety=0.5", "contact.torque=exact"], fidelity: paper, delta_end: 1.6}
  ref-s16: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 16, set_opts: ["run.dt_safety=0.5"], fidelity: paper, delta_end: 1.6}
  half-s16: {set: half, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 16, set_opts: ["run.dt_safety=0.25"], fidelity: paper, delta_end: 1.6}
  auto-s16: {set: auto, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 16, set_opts: [], fidelity: paper, delta_end: 1.6}
  f1.0-s16: {set: f1.0, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 16, set_opts: ["run.dt_safety=1.0"], fidelity: paper, delta_end: 1.6}
  exact-s16: {set: exact, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 16, set_opts: ["run.dt_safety=0.5", "contact.torque=exact"], fidelity: paper, delta_end: 1.6}
  ref-s17: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 17, set_opts: ["run.dt_safety=0.5"], fidelity: paper, delta_end: 1.6}
  half-s17: {set: half, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 17, set_opts: ["run.dt_safety=0.25"], fidelity: paper, delta_end: 1.6}
  auto-s17: {set: auto, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 17, set_opts: [], fidelity: paper, delta_end: 1.6}
  f1.0-s17: {set: f1.0, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 17, set_opts: ["run.dt_safety=1.0"], fidelity: paper, delta_end: 1.6}
  exact-s17: {set: exact, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 17, set_opts: ["run.dt_safety=0.5", "contact.torque=exact"], fidelity: paper, delta_end: 1.6}
  ref-s18: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 18, set_opts: ["run.dt_safety=0.5"], fidelity: paper, delta_end: 1.6}
  half-s18: {set: half, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 18, set_opts: ["run.dt_safety=0.25"], fidelity: paper, delta_end: 1.6}
  auto-s18: {set: auto, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 18, set_opts: [], fidelity: paper, delta_end: 1.6}
  f1.0-s18: {set: f1.0, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 18, set_opts: ["run.dt_safety=1.0"], fidelity: paper, delta_end: 1.6}
  exact-s18: {set: exact, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 18, set_opts: ["run.dt_safety=0.5", "contact.torque=exact"], fidelity: paper, delta_end: 1.6}
  ref-s19: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 19, set_opts: ["run.dt_safety=0.5"], fidelity: paper, delta_end: 1.6}
  half-s19: {set: half, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 19, set_opts: ["run.dt_safety=0.25"], fidelity: paper, delta_end: 1.6}
  auto-s19: {set: auto, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 19, set_opts: [], fidelity: paper, delta_end: 1.6}
  f1.0-s19: {set: f1.0, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 19, set_opts: ["run.dt_safety=1.0"], fidelity: paper, delta_end: 1.6}
  exact-s19: {set: exact, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 19, set_opts: ["run.dt_safety=0.5", "contact.torque=exact"], fidelity: paper, delta_end: 1.6}
  ref-s20: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 20, set_opts: ["run.dt_safety=0.5"], fidelity: paper, delta_end: 1.6}
  half-s20: {set: half, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 20, set_opts: ["run.dt_safety=0.25"], fidelity: paper, delta_end: 1.6}
  auto-s20: {set: auto, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 20, set_opts: [], fidelity: paper, delta_end: 1.6}
  f1.0-s20: {set: f1.0, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 20, set_opts: ["run.dt_safety=1.0"], fidelity: paper, delta_end: 1.6}
  exact-s20: {set: exact, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 20, set_opts: ["run.dt_safety=0.5", "contact.torque=exact"], fidelity: paper, delta_end: 1.6}
  ref-s21: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 21, set_opts: ["run.dt_safety=0.5"], fidelity: paper, delta_end: 1.6}
  half-s21: {set: half, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 21, set_opts: ["run.dt_safety=0.25"], fidelity: paper, delta_end: 1.6}
  auto-s21: {set: auto, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 21, set_opts: [], fidelity: paper, delta_end: 1.6}
  f1.0-s21: {set: f1.0, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 21, set_opts: ["run.dt_safety=1.0"], fidelity: paper, delta_end: 1.6}
  exact-s21: {set: exact, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 21, set_opts: ["run.dt_safety=0.5", "contact.torque=exact"], fidelity: paper, delta_end: 1.6}
  ref-s22: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 22, set_opts: ["run.dt_safety=0.5"], fidelity: paper, delta_end: 1.6}
  half-s22: {set: half, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 22, set_opts: ["run.dt_safety=0.25"], fidelity: paper, delta_end: 1.6}
  auto-s22: {set: auto, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 22, set_opts: [], fidelity: paper, delta_end: 1.6}
  f1.0-s22: {set: f1.0, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 22, set_opts: ["run.dt_safety=1.0"], fidelity: paper, delta_end: 1.6}
  exact-s22: {set: exact, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 22, set_opts: ["run.dt_safety=0.5", "contact.torque=exact"], fidelity: paper, delta_end: 1.6}
  ref-s23: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 23, set_opts: ["run.dt_safety=0.5"], fidelity: paper, delta_end: 1.6}
  half-s23: {set: half, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 23, set_opts: ["run.dt_safety=0.25"], fidelity: paper, delta_end: 1.6}
  auto-s23: {set: auto, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 23, set_opts: [], fidelity: paper, delta_end: 1.6}
  f1.0-s23: {set: f1.0, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 23, set_opts: ["run.dt_safety=1.0"], fidelity: paper, delta_end: 1.6}
  exact-s23: {set: exact, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 23, set_opts: ["run.dt_safety=0.5", "contact.torque=exact"], fidelity: paper, delta_end: 1.6}
  ref-s24: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 24, set_opts: ["run.dt_safety=0.5"], fidelity: paper, delta_end: 1.6}
  half-s24: {set: half, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 24, set_opts: ["run.dt_safety=0.25"], fidelity: paper, delta_end: 1.6}
  auto-s24: {set: auto, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 24, set_opts: [], fidelity: paper, delta_end: 1.6}
  f1.0-s24: {set: f1.0, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 24, set_opts: ["run.dt_safety=1.0"], fidelity: paper, delta_end: 1.6}
  exact-s24: {set: exact, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 24, set_opts: ["run.dt_safety=0.5", "contact.torque=exact"], fidelity: paper, delta_end: 1.6}
  ref-s25: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 25, set_opts: ["run.dt_safety=0.5"], fidelity: paper, delta_end: 1.6}
  half-s25: {set: half, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 25, set_opts: ["run.dt_safety=0.25"], fidelity: paper, delta_end: 1.6}
  auto-s25: {set: auto, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 25, set_opts: [], fidelity: paper, delta_end: 1.6}
  f1.0-s25: {set: f1.0, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 25, set_opts: ["run.dt_safety=1.0"], fidelity: paper, delta_end: 1.6}
  exact-s25: {set: exact, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 25, set_opts: ["run.dt_safety=0.5", "contact.torque=exact"], fidelity: paper, delta_end: 1.6}
  ref-s26: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 26, set_opts: ["run.dt_safety=0.5"], fidelity: paper, delta_end: 1.6}
  half-s26: {set: half, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 26, set_opts: ["run.dt_safety=0.25"], fidelity: paper, delta_end: 1.6}
  auto-s26: {set: auto, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 26, set_opts: [], fidelity: paper, delta_end: 1.6}
  f1.0-s26: {set: f1.0, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 26, set_opts: ["run.dt_safety=1.0"], fidelity: paper, delta_end: 1.6}
  exact-s26: {set: exact, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 26, set_opts: ["run.dt_safety=0.5", "contact.torque=exact"], fidelity: paper, delta_end: 1.6}
  ref-s27: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 27, set_opts: ["run.dt_safety=0.5"], fidelity: paper, delta_end: 1.6}
  half-s27: {set: half, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 27, set_opts: ["run.dt_safety=0.25"], fidelity: paper, delta_end: 1.6}
  auto-s27: {set: auto, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 27, set_opts: [], fidelity: paper, delta_end: 1.6}
  f1.0-s27: {set: f1.0, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 27, set_opts: ["run.dt_safety=1.0"], fidelity: paper, delta_end: 1.6}
  exact-s27: {set: exact, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 27, set_opts: ["run.dt_safety=0.5", "contact.torque=exact"], fidelity: paper, delta_end: 1.6}
  ref-s28: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 28, set_opts: ["run.dt_safety=0.5"], fidelity: paper, delta_end: 1.6}
  half-s28: {set: half, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 28, set_opts: ["run.dt_safety=0.25"], fidelity: paper, delta_end: 1.6}
  auto-s28: {set: auto, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 28, set_opts: [], fidelity: paper, delta_end: 1.6}
  f1.0-s28: {set: f1.0, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 28, set_opts: ["run.dt_safety=1.0"], fidelity: paper, delta_end: 1.6}
  exact-s28: {set: exact, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 28, set_opts: ["run.dt_safety=0.5", "contact.torque=exact"], fidelity: paper, delta_end: 1.6}
  ref-s29: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 29, set_opts: ["run.dt_safety=0.5"], fidelity: paper, delta_end: 1.6}
  half-s29: {set: half, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 29, set_opts: ["run.dt_safety=0.25"], fidelity: paper, delta_end: 1.6}
  auto-s29: {set: auto, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 29, set_opts: [], fidelity: paper, delta_end: 1.6}
  f1.0-s29: {set: f1.0, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 29, set_opts: ["run.dt_safety=1.0"], fidelity: paper, delta_end: 1.6}
  exact-s29: {set: exact, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 29, set_opts: ["run.dt_safety=0.5", "contact.torque=exact"], fidelity: paper, delta_end: 1.6}
  ref-s30: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 30, set_opts: ["run.dt_safety=0.5"], fidelity: paper, delta_end: 1.6}
  half-s30: {set: half, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 30, set_opts: ["run.dt_safety=0.25"], fidelity: paper, delta_end: 1.6}
  auto-s30: {set: auto, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 30, set_opts: [], fidelity: paper, delta_end: 1.6}
  f1.0-s30: {set: f1.0, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 30, set_opts: ["run.dt_safety=1.0"], fidelity: paper, delta_end: 1.6}
  exact-s30: {set: exact, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 30, set_opts: ["run.dt_safety=0.5", "contact.torque=exact"], fidelity: paper, delta_end: 1.6}
  v0.1-s1: {set: v0.1, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 1, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.1"], fidelity: paper, delta_end: 1.6}
  v0.05-s1: {set: v0.05, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 1, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.05"], fidelity: paper, delta_end: 1.6}
  linear-s1: {set: linear, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 1, set_opts: ["run.dt_safety=0.5", "contact.law=volume_linear"], fidelity: paper, delta_end: 1.6}
  v0.1-s2: {set: v0.1, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 2, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.1"], fidelity: paper, delta_end: 1.6}
  v0.05-s2: {set: v0.05, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 2, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.05"], fidelity: paper, delta_end: 1.6}
  linear-s2: {set: linear, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 2, set_opts: ["run.dt_safety=0.5", "contact.law=volume_linear"], fidelity: paper, delta_end: 1.6}
  v0.1-s3: {set: v0.1, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 3, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.1"], fidelity: paper, delta_end: 1.6}
  v0.05-s3: {set: v0.05, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 3, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.05"], fidelity: paper, delta_end: 1.6}
  linear-s3: {set: linear, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 3, set_opts: ["run.dt_safety=0.5", "contact.law=volume_linear"], fidelity: paper, delta_end: 1.6}
  v0.1-s4: {set: v0.1, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 4, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.1"], fidelity: paper, delta_end: 1.6}
  v0.05-s4: {set: v0.05, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 4, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.05"], fidelity: paper, delta_end: 1.6}
  linear-s4: {set: linear, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 4, set_opts: ["run.dt_safety=0.5", "contact.law=volume_linear"], fidelity: paper, delta_end: 1.6}
  v0.1-s5: {set: v0.1, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 5, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.1"], fidelity: paper, delta_end: 1.6}
  v0.05-s5: {set: v0.05, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 5, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.05"], fidelity: paper, delta_end: 1.6}
  linear-s5: {set: linear, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 5, set_opts: ["run.dt_safety=0.5", "contact.law=volume_linear"], fidelity: paper, delta_end: 1.6}
  v0.1-s6: {set: v0.1, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 6, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.1"], fidelity: paper, delta_end: 1.6}
  v0.05-s6: {set: v0.05, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 6, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.05"], fidelity: paper, delta_end: 1.6}
  linear-s6: {set: linear, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 6, set_opts: ["run.dt_safety=0.5", "contact.law=volume_linear"], fidelity: paper, delta_end: 1.6}
  v0.1-s7: {set: v0.1, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 7, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.1"], fidelity: paper, delta_end: 1.6}
  v0.05-s7: {set: v0.05, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 7, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.05"], fidelity: paper, delta_end: 1.6}
  linear-s7: {set: linear, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 7, set_opts: ["run.dt_safety=0.5", "contact.law=volume_linear"], fidelity: paper, delta_end: 1.6}
  v0.1-s8: {set: v0.1, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 8, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.1"], fidelity: paper, delta_end: 1.6}
  v0.05-s8: {set: v0.05, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 8, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.05"], fidelity: paper, delta_end: 1.6}
  linear-s8: {set: linear, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 8, set_opts: ["run.dt_safety=0.5", "contact.law=volume_linear"], fidelity: paper, delta_end: 1.6}
  v0.1-s9: {set: v0.1, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 9, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.1"], fidelity: paper, delta_end: 1.6}
  v0.05-s9: {set: v0.05, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 9, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.05"], fidelity: paper, delta_end: 1.6}
  linear-s9: {set: linear, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 9, set_opts: ["run.dt_safety=0.5", "contact.law=volume_linear"], fidelity: paper, delta_end: 1.6}
  v0.1-s10: {set: v0.1, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 10, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.1"], fidelity: paper, delta_end: 1.6}
  v0.05-s10: {set: v0.05, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 10, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.05"], fidelity: paper, delta_end: 1.6}
  linear-s10: {set: linear, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 10, set_opts: ["run.dt_safety=0.5", "contact.law=volume_linear"], fidelity: paper, delta_end: 1.6}
  v0.1-s11: {set: v0.1, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 11, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.1"], fidelity: paper, delta_end: 1.6}
  v0.05-s11: {set: v0.05, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 11, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.05"], fidelity: paper, delta_end: 1.6}
  linear-s11: {set: linear, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 11, set_opts: ["run.dt_safety=0.5", "contact.law=volume_linear"], fidelity: paper, delta_end: 1.6}
  v0.1-s12: {set: v0.1, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 12, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.1"], fidelity: paper, delta_end: 1.6}
  v0.05-s12: {set: v0.05, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 12, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.05"], fidelity: paper, delta_end: 1.6}
  linear-s12: {set: linear, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 12, set_opts: ["run.dt_safety=0.5", "contact.law=volume_linear"], fidelity: paper, delta_end: 1.6}
  v0.1-s13: {set: v0.1, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 13, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.1"], fidelity: paper, delta_end: 1.6}
  v0.05-s13: {set: v0.05, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 13, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.05"], fidelity: paper, delta_end: 1.6}
  linear-s13: {set: linear, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 13, set_opts: ["run.dt_safety=0.5", "contact.law=volume_linear"], fidelity: paper, delta_end: 1.6}
  v0.1-s14: {set: v0.1, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 14, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.1"], fidelity: paper, delta_end: 1.6}
  v0.05-s14: {set: v0.05, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 14, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.05"], fidelity: paper, delta_end: 1.6}
  linear-s14: {set: linear, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 14, set_opts: ["run.dt_safety=0.5", "contact.law=volume_linear"], fidelity: paper, delta_end: 1.6}
  v0.1-s15: {set: v0.1, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 15, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.1"], fidelity: paper, delta_end: 1.6}
  v0.05-s15: {set: v0.05, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 15, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.05"], fidelity: paper, delta_end: 1.6}
  linear-s15: {set: linear, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 15, set_opts: ["run.dt_safety=0.5", "contact.law=volume_linear"], fidelity: paper, delta_end: 1.6}
  v0.1-s16: {set: v0.1, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 16, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.1"], fidelity: paper, delta_end: 1.6}
  v0.05-s16: {set: v0.05, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 16, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.05"], fidelity: paper, delta_end: 1.6}
  linear-s16: {set: linear, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 16, set_opts: ["run.dt_safety=0.5", "contact.law=volume_linear"], fidelity: paper, delta_end: 1.6}
  v0.1-s17: {set: v0.1, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 17, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.1"], fidelity: paper, delta_end: 1.6}
  v0.05-s17: {set: v0.05, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 17, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.05"], fidelity: paper, delta_end: 1.6}
  linear-s17: {set: linear, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 17, set_opts: ["run.dt_safety=0.5", "contact.law=volume_linear"], fidelity: paper, delta_end: 1.6}
  v0.1-s18: {set: v0.1, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 18, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.1"], fidelity: paper, delta_end: 1.6}
  v0.05-s18: {set: v0.05, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 18, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.05"], fidelity: paper, delta_end: 1.6}
  linear-s18: {set: linear, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 18, set_opts: ["run.dt_safety=0.5", "contact.law=volume_linear"], fidelity: paper, delta_end: 1.6}
  v0.1-s19: {set: v0.1, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 19, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.1"], fidelity: paper, delta_end: 1.6}
  v0.05-s19: {set: v0.05, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 19, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.05"], fidelity: paper, delta_end: 1.6}
  linear-s19: {set: linear, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 19, set_opts: ["run.dt_safety=0.5", "contact.law=volume_linear"], fidelity: paper, delta_end: 1.6}
  v0.1-s20: {set: v0.1, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 20, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.1"], fidelity: paper, delta_end: 1.6}
  v0.05-s20: {set: v0.05, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 20, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.05"], fidelity: paper, delta_end: 1.6}
  linear-s20: {set: linear, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 20, set_opts: ["run.dt_safety=0.5", "contact.law=volume_linear"], fidelity: paper, delta_end: 1.6}
  v0.1-s21: {set: v0.1, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 21, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.1"], fidelity: paper, delta_end: 1.6}
  v0.05-s21: {set: v0.05, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 21, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.05"], fidelity: paper, delta_end: 1.6}
  linear-s21: {set: linear, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 21, set_opts: ["run.dt_safety=0.5", "contact.law=volume_linear"], fidelity: paper, delta_end: 1.6}
  v0.1-s22: {set: v0.1, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 22, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.1"], fidelity: paper, delta_end: 1.6}
  v0.05-s22: {set: v0.05, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 22, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.05"], fidelity: paper, delta_end: 1.6}
  linear-s22: {set: linear, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 22, set_opts: ["run.dt_safety=0.5", "contact.law=volume_linear"], fidelity: paper, delta_end: 1.6}
  v0.1-s23: {set: v0.1, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 23, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.1"], fidelity: paper, delta_end: 1.6}
  v0.05-s23: {set: v0.05, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 23, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.05"], fidelity: paper, delta_end: 1.6}
  linear-s23: {set: linear, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 23, set_opts: ["run.dt_safety=0.5", "contact.law=volume_linear"], fidelity: paper, delta_end: 1.6}
  v0.1-s24: {set: v0.1, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 24, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.1"], fidelity: paper, delta_end: 1.6}
  v0.05-s24: {set: v0.05, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 24, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.05"], fidelity: paper, delta_end: 1.6}
  linear-s24: {set: linear, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 24, set_opts: ["run.dt_safety=0.5", "contact.law=volume_linear"], fidelity: paper, delta_end: 1.6}
  v0.1-s25: {set: v0.1, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 25, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.1"], fidelity: paper, delta_end: 1.6}
  v0.05-s25: {set: v0.05, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 25, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.05"], fidelity: paper, delta_end: 1.6}
  linear-s25: {set: linear, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 25, set_opts: ["run.dt_safety=0.5", "contact.law=volume_linear"], fidelity: paper, delta_end: 1.6}
  v0.1-s26: {set: v0.1, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 26, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.1"], fidelity: paper, delta_end: 1.6}
  v0.05-s26: {set: v0.05, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 26, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.05"], fidelity: paper, delta_end: 1.6}
  linear-s26: {set: linear, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 26, set_opts: ["run.dt_safety=0.5", "contact.law=volume_linear"], fidelity: paper, delta_end: 1.6}
  v0.1-s27: {set: v0.1, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 27, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.1"], fidelity: paper, delta_end: 1.6}
  v0.05-s27: {set: v0.05, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 27, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.05"], fidelity: paper, delta_end: 1.6}
  linear-s27: {set: linear, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 27, set_opts: ["run.dt_safety=0.5", "contact.law=volume_linear"], fidelity: paper, delta_end: 1.6}
  v0.1-s28: {set: v0.1, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 28, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.1"], fidelity: paper, delta_end: 1.6}
  v0.05-s28: {set: v0.05, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 28, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.05"], fidelity: paper, delta_end: 1.6}
  linear-s28: {set: linear, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 28, set_opts: ["run.dt_safety=0.5", "contact.law=volume_linear"], fidelity: paper, delta_end: 1.6}
  v0.1-s29: {set: v0.1, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 29, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.1"], fidelity: paper, delta_end: 1.6}
  v0.05-s29: {set: v0.05, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 29, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.05"], fidelity: paper, delta_end: 1.6}
  linear-s29: {set: linear, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 29, set_opts: ["run.dt_safety=0.5", "contact.law=volume_linear"], fidelity: paper, delta_end: 1.6}
  v0.1-s30: {set: v0.1, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 30, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.1"], fidelity: paper, delta_end: 1.6}
  v0.05-s30: {set: v0.05, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 30, set_opts: ["run.dt_safety=0.5", "ridging.velocity=0.05"], fidelity: paper, delta_end: 1.6}
  linear-s30: {set: linear, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 30, set_opts: ["run.dt_safety=0.5", "contact.law=volume_linear"], fidelity: paper, delta_end: 1.6}
  cs1.0-s1: {set: cs1.0, paired: false, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 1, set_opts: ["run.dt_safety=0.5", "ridging.cell_size_ratio=1.0"], fidelity: paper, delta_end: 1.6}
  cs2.0-s1: {set: cs2.0, paired: false, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 1, set_opts: ["run.dt_safety=0.5", "ridging.cell_size_ratio=2.0"], fidelity: paper, delta_end: 1.6}
  cs1.0-s2: {set: cs1.0, paired: false, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 2, set_opts: ["run.dt_safety=0.5", "ridging.cell_size_ratio=1.0"], fidelity: paper, delta_end: 1.6}
  cs2.0-s2: {set: cs2.0, paired: false, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 2, set_opts: ["run.dt_safety=0.5", "ridging.cell_size_ratio=2.0"], fidelity: paper, delta_end: 1.6}
  cs1.0-s3: {set: cs1.0, paired: false, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 3, set_opts: ["run.dt_safety=0.5", "ridging.cell_size_ratio=1.0"], fidelity: paper, delta_end: 1.6}
  cs2.0-s3: {set: cs2.0, paired: false, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 3, set_opts: ["run.dt_safety=0.5", "ridging.cell_size_ratio=2.0"], fidelity: paper, delta_end: 1.6}
  cs1.0-s4: {set: cs1.0, paired: false, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 4, set_opts: ["run.dt_safety=0.5", "ridging.cell_size_ratio=1.0"], fidelity: paper, delta_end: 1.6}
  cs2.0-s4: {set: cs2.0, paired: false, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 4, set_opts: ["run.dt_safety=0.5", "ridging.cell_size_ratio=2.0"], fidelity: paper, delta_end: 1.6}
  cs1.0-s5: {set: cs1.0, paired: false, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 5, set_opts: ["run.dt_safety=0.5", "ridging.cell_size_ratio=1.0"], fidelity: paper, delta_end: 1.6}
  cs2.0-s5: {set: cs2.0, paired: false, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 5, set_opts: ["run.dt_safety=0.5", "ridging.cell_size_ratio=2.0"], fidelity: paper, delta_end: 1.6}
  cs1.0-s6: {set: cs1.0, paired: false, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 6, set_opts: ["run.dt_safety=0.5", "ridging.cell_size_ratio=1.0"], fidelity: paper, delta_end: 1.6}
  cs2.0-s6: {set: cs2.0, paired: false, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 6, set_opts: ["run.dt_safety=0.5", "ridging.cell_size_ratio=2.0"], fidelity: paper, delta_end: 1.6}
  cs1.0-s7: {set: cs1.0, paired: false, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 7, set_opts: ["run.dt_safety=0.5", "ridging.cell_size_ratio=1.0"], fidelity: paper, delta_end: 1.6}
  cs2.0-s7: {set: cs2.0, paired: false, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 7, set_opts: ["run.dt_safety=0.5", "ridging.cell_size_ratio=2.0"], fidelity: paper, delta_end: 1.6}
  cs1.0-s8: {set: cs1.0, paired: false, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 8, set_opts: ["run.dt_safety=0.5", "ridging.cell_size_ratio=1.0"], fidelity: paper, delta_end: 1.6}
  cs2.0-s8: {set: cs2.0, paired: false, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 8, set_opts: ["run.dt_safety=0.5", "ridging.cell_size_ratio=2.0"], fidelity: paper, delta_end: 1.6}
  cs1.0-s9: {set: cs1.0, paired: false, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 9, set_opts: ["run.dt_safety=0.5", "ridging.cell_size_ratio=1.0"], fidelity: paper, delta_end: 1.6}
  cs2.0-s9: {set: cs2.0, paired: false, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 9, set_opts: ["run.dt_safety=0.5", "ridging.cell_size_ratio=2.0"], fidelity: paper, delta_end: 1.6}
  cs1.0-s10: {set: cs1.0, paired: false, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 10, set_opts: ["run.dt_safety=0.5", "ridging.cell_size_ratio=1.0"], fidelity: paper, delta_end: 1.6}
  cs2.0-s10: {set: cs2.0, paired: false, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 10, set_opts: ["run.dt_safety=0.5", "ridging.cell_size_ratio=2.0"], fidelity: paper, delta_end: 1.6}
  mid-s1: {set: mid, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 1, set_opts: ["run.damping_velocity=midpoint"], fidelity: paper, delta_end: 1.6}
  midhalf-s1: {set: midhalf, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 1, set_opts: ["run.damping_velocity=midpoint", "run.dt_safety=0.4"], fidelity: paper, delta_end: 1.6}
  mid-s2: {set: mid, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 2, set_opts: ["run.damping_velocity=midpoint"], fidelity: paper, delta_end: 1.6}
  midhalf-s2: {set: midhalf, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 2, set_opts: ["run.damping_velocity=midpoint", "run.dt_safety=0.4"], fidelity: paper, delta_end: 1.6}
  mid-s3: {set: mid, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 3, set_opts: ["run.damping_velocity=midpoint"], fidelity: paper, delta_end: 1.6}
  midhalf-s3: {set: midhalf, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 3, set_opts: ["run.damping_velocity=midpoint", "run.dt_safety=0.4"], fidelity: paper, delta_end: 1.6}
  mid-s4: {set: mid, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 4, set_opts: ["run.damping_velocity=midpoint"], fidelity: paper, delta_end: 1.6}
  midhalf-s4: {set: midhalf, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 4, set_opts: ["run.damping_velocity=midpoint", "run.dt_safety=0.4"], fidelity: paper, delta_end: 1.6}
  mid-s5: {set: mid, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 5, set_opts: ["run.damping_velocity=midpoint"], fidelity: paper, delta_end: 1.6}
  midhalf-s5: {set: midhalf, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 5, set_opts: ["run.damping_velocity=midpoint", "run.dt_safety=0.4"], fidelity: paper, delta_end: 1.6}
  mid-s6: {set: mid, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 6, set_opts: ["run.damping_velocity=midpoint"], fidelity: paper, delta_end: 1.6}
  midhalf-s6: {set: midhalf, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 6, set_opts: ["run.damping_velocity=midpoint", "run.dt_safety=0.4"], fidelity: paper, delta_end: 1.6}
  mid-s7: {set: mid, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 7, set_opts: ["run.damping_velocity=midpoint"], fidelity: paper, delta_end: 1.6}
  midhalf-s7: {set: midhalf, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 7, set_opts: ["run.damping_velocity=midpoint", "run.dt_safety=0.4"], fidelity: paper, delta_end: 1.6}
  mid-s8: {set: mid, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 8, set_opts: ["run.damping_velocity=midpoint"], fidelity: paper, delta_end: 1.6}
  midhalf-s8: {set: midhalf, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 8, set_opts: ["run.damping_velocity=midpoint", "run.dt_safety=0.4"], fidelity: paper, delta_end: 1.6}
  mid-s9: {set: mid, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 9, set_opts: ["run.damping_velocity=midpoint"], fidelity: paper, delta_end: 1.6}
  midhalf-s9: {set: midhalf, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 9, set_opts: ["run.damping_velocity=midpoint", "run.dt_safety=0.4"], fidelity: paper, delta_end: 1.6}
  mid-s10: {set: mid, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 10, set_opts: ["run.damping_velocity=midpoint"], fidelity: paper, delta_end: 1.6}
  midhalf-s10: {set: midhalf, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 10, set_opts: ["run.damping_velocity=midpoint", "run.dt_safety=0.4"], fidelity: paper, delta_end: 1.6}
  mid-s11: {set: mid, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 11, set_opts: ["run.damping_velocity=midpoint"], fidelity: paper, delta_end: 1.6}
  midhalf-s11: {set: midhalf, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 11, set_opts: ["run.damping_velocity=midpoint", "run.dt_safety=0.4"], fidelity: paper, delta_end: 1.6}
  mid-s12: {set: mid, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 12, set_opts: ["run.damping_velocity=midpoint"], fidelity: paper, delta_end: 1.6}
  midhalf-s12: {set: midhalf, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 12, set_opts: ["run.damping_velocity=midpoint", "run.dt_safety=0.4"], fidelity: paper, delta_end: 1.6}
  mid-s13: {set: mid, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 13, set_opts: ["run.damping_velocity=midpoint"], fidelity: paper, delta_end: 1.6}
  midhalf-s13: {set: midhalf, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 13, set_opts: ["run.damping_velocity=midpoint", "run.dt_safety=0.4"], fidelity: paper, delta_end: 1.6}
  mid-s14: {set: mid, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 14, set_opts: ["run.damping_velocity=midpoint"], fidelity: paper, delta_end: 1.6}
  midhalf-s14: {set: midhalf, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 14, set_opts: ["run.damping_velocity=midpoint", "run.dt_safety=0.4"], fidelity: paper, delta_end: 1.6}
  mid-s15: {set: mid, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 15, set_opts: ["run.damping_velocity=midpoint"], fidelity: paper, delta_end: 1.6}
  midhalf-s15: {set: midhalf, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 15, set_opts: ["run.damping_velocity=midpoint", "run.dt_safety=0.4"], fidelity: paper, delta_end: 1.6}
  mid-s16: {set: mid, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 16, set_opts: ["run.damping_velocity=midpoint"], fidelity: paper, delta_end: 1.6}
  midhalf-s16: {set: midhalf, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 16, set_opts: ["run.damping_velocity=midpoint", "run.dt_safety=0.4"], fidelity: paper, delta_end: 1.6}
  mid-s17: {set: mid, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 17, set_opts: ["run.damping_velocity=midpoint"], fidelity: paper, delta_end: 1.6}
  midhalf-s17: {set: midhalf, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 17, set_opts: ["run.damping_velocity=midpoint", "run.dt_safety=0.4"], fidelity: paper, delta_end: 1.6}
  mid-s18: {set: mid, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 18, set_opts: ["run.damping_velocity=midpoint"], fidelity: paper, delta_end: 1.6}
  midhalf-s18: {set: midhalf, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 18, set_opts: ["run.damping_velocity=midpoint", "run.dt_safety=0.4"], fidelity: paper, delta_end: 1.6}
  mid-s19: {set: mid, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 19, set_opts: ["run.damping_velocity=midpoint"], fidelity: paper, delta_end: 1.6}
  midhalf-s19: {set: midhalf, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 19, set_opts: ["run.damping_velocity=midpoint", "run.dt_safety=0.4"], fidelity: paper, delta_end: 1.6}
  mid-s20: {set: mid, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 20, set_opts: ["run.damping_velocity=midpoint"], fidelity: paper, delta_end: 1.6}
  midhalf-s20: {set: midhalf, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 20, set_opts: ["run.damping_velocity=midpoint", "run.dt_safety=0.4"], fidelity: paper, delta_end: 1.6}
  mid-s21: {set: mid, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 21, set_opts: ["run.damping_velocity=midpoint"], fidelity: paper, delta_end: 1.6}
  midhalf-s21: {set: midhalf, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 21, set_opts: ["run.damping_velocity=midpoint", "run.dt_safety=0.4"], fidelity: paper, delta_end: 1.6}
  mid-s22: {set: mid, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 22, set_opts: ["run.damping_velocity=midpoint"], fidelity: paper, delta_end: 1.6}
  midhalf-s22: {set: midhalf, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 22, set_opts: ["run.damping_velocity=midpoint", "run.dt_safety=0.4"], fidelity: paper, delta_end: 1.6}
  mid-s23: {set: mid, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 23, set_opts: ["run.damping_velocity=midpoint"], fidelity: paper, delta_end: 1.6}
  midhalf-s23: {set: midhalf, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 23, set_opts: ["run.damping_velocity=midpoint", "run.dt_safety=0.4"], fidelity: paper, delta_end: 1.6}
  mid-s24: {set: mid, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 24, set_opts: ["run.damping_velocity=midpoint"], fidelity: paper, delta_end: 1.6}
  midhalf-s24: {set: midhalf, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 24, set_opts: ["run.damping_velocity=midpoint", "run.dt_safety=0.4"], fidelity: paper, delta_end: 1.6}
  mid-s25: {set: mid, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 25, set_opts: ["run.damping_velocity=midpoint"], fidelity: paper, delta_end: 1.6}
  midhalf-s25: {set: midhalf, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 25, set_opts: ["run.damping_velocity=midpoint", "run.dt_safety=0.4"], fidelity: paper, delta_end: 1.6}
  mid-s26: {set: mid, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 26, set_opts: ["run.damping_velocity=midpoint"], fidelity: paper, delta_end: 1.6}
  midhalf-s26: {set: midhalf, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 26, set_opts: ["run.damping_velocity=midpoint", "run.dt_safety=0.4"], fidelity: paper, delta_end: 1.6}
  mid-s27: {set: mid, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 27, set_opts: ["run.damping_velocity=midpoint"], fidelity: paper, delta_end: 1.6}
  midhalf-s27: {set: midhalf, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 27, set_opts: ["run.damping_velocity=midpoint", "run.dt_safety=0.4"], fidelity: paper, delta_end: 1.6}
  mid-s28: {set: mid, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 28, set_opts: ["run.damping_velocity=midpoint"], fidelity: paper, delta_end: 1.6}
  midhalf-s28: {set: midhalf, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 28, set_opts: ["run.damping_velocity=midpoint", "run.dt_safety=0.4"], fidelity: paper, delta_end: 1.6}
  mid-s29: {set: mid, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 29, set_opts: ["run.damping_velocity=midpoint"], fidelity: paper, delta_end: 1.6}
  midhalf-s29: {set: midhalf, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 29, set_opts: ["run.damping_velocity=midpoint", "run.dt_safety=0.4"], fidelity: paper, delta_end: 1.6}
  mid-s30: {set: mid, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 30, set_opts: ["run.damping_velocity=midpoint"], fidelity: paper, delta_end: 1.6}
  midhalf-s30: {set: midhalf, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 30, set_opts: ["run.damping_velocity=midpoint", "run.dt_safety=0.4"], fidelity: paper, delta_end: 1.6}
  # the drag held over 8 steps (water.drag_interval, lib/MODEL.md §5) on top of mid: seeds 1-30
  midhold-s1: {set: midhold, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 1, set_opts: ["run.damping_velocity=midpoint", "water.drag_interval=8"], fidelity: paper, delta_end: 1.6}
  midhold-s2: {set: midhold, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 2, set_opts: ["run.damping_velocity=midpoint", "water.drag_interval=8"], fidelity: paper, delta_end: 1.6}
  midhold-s3: {set: midhold, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 3, set_opts: ["run.damping_velocity=midpoint", "water.drag_interval=8"], fidelity: paper, delta_end: 1.6}
  midhold-s4: {set: midhold, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 4, set_opts: ["run.damping_velocity=midpoint", "water.drag_interval=8"], fidelity: paper, delta_end: 1.6}
  midhold-s5: {set: midhold, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 5, set_opts: ["run.damping_velocity=midpoint", "water.drag_interval=8"], fidelity: paper, delta_end: 1.6}
  midhold-s6: {set: midhold, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 6, set_opts: ["run.damping_velocity=midpoint", "water.drag_interval=8"], fidelity: paper, delta_end: 1.6}
  midhold-s7: {set: midhold, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 7, set_opts: ["run.damping_velocity=midpoint", "water.drag_interval=8"], fidelity: paper, delta_end: 1.6}
  midhold-s8: {set: midhold, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 8, set_opts: ["run.damping_velocity=midpoint", "water.drag_interval=8"], fidelity: paper, delta_end: 1.6}
  midhold-s9: {set: midhold, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 9, set_opts: ["run.damping_velocity=midpoint", "water.drag_interval=8"], fidelity: paper, delta_end: 1.6}
  midhold-s10: {set: midhold, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 10, set_opts: ["run.damping_velocity=midpoint", "water.drag_interval=8"], fidelity: paper, delta_end: 1.6}
  midhold-s11: {set: midhold, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 11, set_opts: ["run.damping_velocity=midpoint", "water.drag_interval=8"], fidelity: paper, delta_end: 1.6}
  midhold-s12: {set: midhold, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 12, set_opts: ["run.damping_velocity=midpoint", "water.drag_interval=8"], fidelity: paper, delta_end: 1.6}
  midhold-s13: {set: midhold, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 13, set_opts: ["run.damping_velocity=midpoint", "water.drag_interval=8"], fidelity: paper, delta_end: 1.6}
  midhold-s14: {set: midhold, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 14, set_opts: ["run.damping_velocity=midpoint", "water.drag_interval=8"], fidelity: paper, delta_end: 1.6}
  midhold-s15: {set: midhold, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 15, set_opts: ["run.damping_velocity=midpoint", "water.drag_interval=8"], fidelity: paper, delta_end: 1.6}
  midhold-s16: {set: midhold, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 16, set_opts: ["run.damping_velocity=midpoint", "water.drag_interval=8"], fidelity: paper, delta_end: 1.6}
  midhold-s17: {set: midhold, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 17, set_opts: ["run.damping_velocity=midpoint", "water.drag_interval=8"], fidelity: paper, delta_end: 1.6}
  midhold-s18: {set: midhold, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 18, set_opts: ["run.damping_velocity=midpoint", "water.drag_interval=8"], fidelity: paper, delta_end: 1.6}
  midhold-s19: {set: midhold, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 19, set_opts: ["run.damping_velocity=midpoint", "water.drag_interval=8"], fidelity: paper, delta_end: 1.6}
  midhold-s20: {set: midhold, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 20, set_opts: ["run.damping_velocity=midpoint", "water.drag_interval=8"], fidelity: paper, delta_end: 1.6}
  midhold-s21: {set: midhold, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 21, set_opts: ["run.damping_velocity=midpoint", "water.drag_interval=8"], fidelity: paper, delta_end: 1.6}
  midhold-s22: {set: midhold, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 22, set_opts: ["run.damping_velocity=midpoint", "water.drag_interval=8"], fidelity: paper, delta_end: 1.6}
  midhold-s23: {set: midhold, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 23, set_opts: ["run.damping_velocity=midpoint", "water.drag_interval=8"], fidelity: paper, delta_end: 1.6}
  midhold-s24: {set: midhold, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 24, set_opts: ["run.damping_velocity=midpoint", "water.drag_interval=8"], fidelity: paper, delta_end: 1.6}
  midhold-s25: {set: midhold, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 25, set_opts: ["run.damping_velocity=midpoint", "water.drag_interval=8"], fidelity: paper, delta_end: 1.6}
  midhold-s26: {set: midhold, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 26, set_opts: ["run.damping_velocity=midpoint", "water.drag_interval=8"], fidelity: paper, delta_end: 1.6}
  midhold-s27: {set: midhold, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 27, set_opts: ["run.damping_velocity=midpoint", "water.drag_interval=8"], fidelity: paper, delta_end: 1.6}
  midhold-s28: {set: midhold, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 28, set_opts: ["run.damping_velocity=midpoint", "water.drag_interval=8"], fidelity: paper, delta_end: 1.6}
  midhold-s29: {set: midhold, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 29, set_opts: ["run.damping_velocity=midpoint", "water.drag_interval=8"], fidelity: paper, delta_end: 1.6}
  midhold-s30: {set: midhold, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 30, set_opts: ["run.damping_velocity=midpoint", "water.drag_interval=8"], fidelity: paper, delta_end: 1.6}
