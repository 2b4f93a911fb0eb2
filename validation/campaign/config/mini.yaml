# validation/campaign/config/mini.yaml — the mini ridging ensemble (cases/mini, README there): h = 0.05-0.11 m x
# seeds 1-2 on the reduced S1-type scene, pushed 1.6 m at 0.2 m/s; analyses into paper/data/mini/ (figM, fig2).
# scripts/mini-ensemble runs this config through the workflow (scripts/campaign --config mini). Fields as in
# config/paper.yaml.
name: mini
fidelities:
  paper: []
threads_by_scale: {lab: 1, full: 1}
chunk_wall_s: 2400
runs:
  h0.05-s1: {set: "h0.05", scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 1, set_opts: ["ridging.h=0.05"], fidelity: paper, delta_end: 1.6}
  h0.05-s2: {set: "h0.05", scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 2, set_opts: ["ridging.h=0.05"], fidelity: paper, delta_end: 1.6}
  h0.065-s1: {set: "h0.065", scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 1, set_opts: ["ridging.h=0.065"], fidelity: paper, delta_end: 1.6}
  h0.065-s2: {set: "h0.065", scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 2, set_opts: ["ridging.h=0.065"], fidelity: paper, delta_end: 1.6}
  h0.08-s1: {set: "h0.08", scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 1, set_opts: ["ridging.h=0.08"], fidelity: paper, delta_end: 1.6}
  h0.08-s2: {set: "h0.08", scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 2, set_opts: ["ridging.h=0.08"], fidelity: paper, delta_end: 1.6}
  h0.095-s1: {set: "h0.095", scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 1, set_opts: ["ridging.h=0.095"], fidelity: paper, delta_end: 1.6}
  h0.095-s2: {set: "h0.095", scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 2, set_opts: ["ridging.h=0.095"], fidelity: paper, delta_end: 1.6}
  h0.11-s1: {set: "h0.11", scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 1, set_opts: ["ridging.h=0.11"], fidelity: paper, delta_end: 1.6}
  h0.11-s2: {set: "h0.11", scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 2, set_opts: ["ridging.h=0.11"], fidelity: paper, delta_end: 1.6}
# Windows for the reduced scene: running mean 0.2 m, slopes on 0.4 m; phase II imposed from delta = 0.8 m.
figure_data_dir: paper/data/mini
analyses:
  h0.05:
    runs: [h0.05-s1, h0.05-s2]
    options: ["--phase-window", "0.2", "--slope-interval", "0.4", "--phase-start", "0.8"]
  h0.065:
    runs: [h0.065-s1, h0.065-s2]
    options: ["--phase-window", "0.2", "--slope-interval", "0.4", "--phase-start", "0.8"]
  h0.08:
    runs: [h0.08-s1, h0.08-s2]
    options: ["--phase-window", "0.2", "--slope-interval", "0.4", "--phase-start", "0.8"]
  h0.095:
    runs: [h0.095-s1, h0.095-s2]
    options: ["--phase-window", "0.2", "--slope-interval", "0.4", "--phase-start", "0.8"]
  h0.11:
    runs: [h0.11-s1, h0.11-s2]
    options: ["--phase-window", "0.2", "--slope-interval", "0.4", "--phase-start", "0.8"]
  thickness:
    runs: [h0.05-s1, h0.05-s2, h0.065-s1, h0.065-s2, h0.08-s1, h0.08-s2, h0.095-s1, h0.095-s2, h0.11-s1, h0.11-s2]
    options: ["--thickness-ensemble", "--phase-start", "0.8", "--phase-window", "0.2", "--slope-interval", "0.4"]
# Fig. 2 polygons: two snapshots of h = 0.095 m, seed 1 (snapshots every 0.5 s = 0.1 m: 8 -> 0.8 m, 16 -> 1.6 m).
exports:
  fig2:
    run: h0.095-s1
    snapshots: {"0.8": 8, "1.6": 16}
figures:
  figM: [h0.05, h0.065, h0.08, h0.095, h0.11, thickness]
  fig2: [fig2]
