# validation/campaign/config/accuracy-far-field.yaml — the kinematic far field on the accuracy-against-speed chart
# (scripts/accuracy-speed --config accuracy-far-field): cases/mini lengthened to an 8 m floe (S1 material,
# h = 0.095 m, 1.5 m ridge length, 5 l_c = 3.41 m, so 4.6 m of the floe start kinematic), pushed 1.6 m at 0.2 m/s,
# with run.fidelity = "fast"'s other settings given one by one (run.dt = "auto", contact.torque = "exact": the
# preset itself would replace ridging.far_field, which a campaign's set_opts write into the case file); knobs:
# ref = ridging.far_field = "lattice" (everything simulated), ff = "kinematic"; paired seeds 1-30 (the same
# tessellation and edge for both knobs of a seed).
name: accuracy-far-field
fidelities:
  paper: []
threads_by_scale: {lab: 1, full: 1}
chunk_wall_s: 2400
figure_data_dir: null
runs:
  ref-s1: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 1, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=lattice"], fidelity: paper, delta_end: 1.6}
  ff-s1: {set: ff, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 1, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=kinematic"], fidelity: paper, delta_end: 1.6}
  ref-s2: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 2, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=lattice"], fidelity: paper, delta_end: 1.6}
  ff-s2: {set: ff, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 2, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=kinematic"], fidelity: paper, delta_end: 1.6}
  ref-s3: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 3, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=lattice"], fidelity: paper, delta_end: 1.6}
  ff-s3: {set: ff, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 3, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=kinematic"], fidelity: paper, delta_end: 1.6}
  ref-s4: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 4, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=lattice"], fidelity: paper, delta_end: 1.6}
  ff-s4: {set: ff, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 4, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=kinematic"], fidelity: paper, delta_end: 1.6}
  ref-s5: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 5, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=lattice"], fidelity: paper, delta_end: 1.6}
  ff-s5: {set: ff, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 5, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=kinematic"], fidelity: paper, delta_end: 1.6}
  ref-s6: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 6, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=lattice"], fidelity: paper, delta_end: 1.6}
  ff-s6: {set: ff, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 6, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=kinematic"], fidelity: paper, delta_end: 1.6}
  ref-s7: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 7, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=lattice"], fidelity: paper, delta_end: 1.6}
  ff-s7: {set: ff, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 7, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=kinematic"], fidelity: paper, delta_end: 1.6}
  ref-s8: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 8, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=lattice"], fidelity: paper, delta_end: 1.6}
  ff-s8: {set: ff, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 8, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=kinematic"], fidelity: paper, delta_end: 1.6}
  ref-s9: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 9, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=lattice"], fidelity: paper, delta_end: 1.6}
  ff-s9: {set: ff, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 9, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=kinematic"], fidelity: paper, delta_end: 1.6}
  ref-s10: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 10, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=lattice"], fidelity: paper, delta_end: 1.6}
  ff-s10: {set: ff, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 10, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=kinematic"], fidelity: paper, delta_end: 1.6}
  ref-s11: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 11, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=lattice"], fidelity: paper, delta_end: 1.6}
  ff-s11: {set: ff, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 11, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=kinematic"], fidelity: paper, delta_end: 1.6}
  ref-s12: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 12, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=lattice"], fidelity: paper, delta_end: 1.6}
  ff-s12: {set: ff, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 12, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=kinematic"], fidelity: paper, delta_end: 1.6}
  ref-s13: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 13, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=lattice"], fidelity: paper, delta_end: 1.6}
  ff-s13: {set: ff, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 13, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=kinematic"], fidelity: paper, delta_end: 1.6}
  ref-s14: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 14, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=lattice"], fidelity: paper, delta_end: 1.6}
  ff-s14: {set: ff, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 14, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=kinematic"], fidelity: paper, delta_end: 1.6}
  ref-s15: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 15, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=lattice"], fidelity: paper, delta_end: 1.6}
  ff-s15: {set: ff, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 15, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=kinematic"], fidelity: paper, delta_end: 1.6}
  ref-s16: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 16, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=lattice"], fidelity: paper, delta_end: 1.6}
  ff-s16: {set: ff, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 16, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=kinematic"], fidelity: paper, delta_end: 1.6}
  ref-s17: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 17, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=lattice"], fidelity: paper, delta_end: 1.6}
  ff-s17: {set: ff, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 17, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=kinematic"], fidelity: paper, delta_end: 1.6}
  ref-s18: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 18, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=lattice"], fidelity: paper, delta_end: 1.6}
  ff-s18: {set: ff, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 18, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=kinematic"], fidelity: paper, delta_end: 1.6}
  ref-s19: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 19, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=lattice"], fidelity: paper, delta_end: 1.6}
  ff-s19: {set: ff, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 19, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=kinematic"], fidelity: paper, delta_end: 1.6}
  ref-s20: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 20, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=lattice"], fidelity: paper, delta_end: 1.6}
  ff-s20: {set: ff, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 20, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=kinematic"], fidelity: paper, delta_end: 1.6}
  ref-s21: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 21, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=lattice"], fidelity: paper, delta_end: 1.6}
  ff-s21: {set: ff, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 21, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=kinematic"], fidelity: paper, delta_end: 1.6}
  ref-s22: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 22, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=lattice"], fidelity: paper, delta_end: 1.6}
  ff-s22: {set: ff, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 22, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=kinematic"], fidelity: paper, delta_end: 1.6}
  ref-s23: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 23, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=lattice"], fidelity: paper, delta_end: 1.6}
  ff-s23: {set: ff, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 23, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=kinematic"], fidelity: paper, delta_end: 1.6}
  ref-s24: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 24, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=lattice"], fidelity: paper, delta_end: 1.6}
  ff-s24: {set: ff, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 24, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=kinematic"], fidelity: paper, delta_end: 1.6}
  ref-s25: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 25, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=lattice"], fidelity: paper, delta_end: 1.6}
  ff-s25: {set: ff, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 25, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=kinematic"], fidelity: paper, delta_end: 1.6}
  ref-s26: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 26, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=lattice"], fidelity: paper, delta_end: 1.6}
  ff-s26: {set: ff, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 26, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=kinematic"], fidelity: paper, delta_end: 1.6}
  ref-s27: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 27, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=lattice"], fidelity: paper, delta_end: 1.6}
  ff-s27: {set: ff, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 27, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=kinematic"], fidelity: paper, delta_end: 1.6}
  ref-s28: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 28, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=lattice"], fidelity: paper, delta_end: 1.6}
  ff-s28: {set: ff, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 28, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=kinematic"], fidelity: paper, delta_end: 1.6}
  ref-s29: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 29, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=lattice"], fidelity: paper, delta_end: 1.6}
  ff-s29: {set: ff, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 29, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=kinematic"], fidelity: paper, delta_end: 1.6}
  ref-s30: {set: ref, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 30, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=lattice"], fidelity: paper, delta_end: 1.6}
  ff-s30: {set: ff, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 30, set_opts: ["run.dt=auto", "contact.torque=exact", "ridging.floe_length=8", "ridging.far_field=kinematic"], fidelity: paper, delta_end: 1.6}
