# validation/campaign/config/paper.yaml — every run of the paper's campaign (Muchow & Polojärvi 2024, "P" below).
# Read by validation/campaign/Snakefile (scripts/campaign --config paper). One entry per run, written out in full:
#   set      the analysis set it belongs to (S1..S4 lab, S1..S4 full, S1x/S4x thick ice, L10 ridge length)
#   scale    lab (lambda = 1) or full (lambda = 10: `ridgedem scale CASE --lambda 10`, P Sec. 2.2.2)
#   case     source case in cases/;  lambda: the scale factor handed to `ridgedem scale`
#   seed     run.seed (tessellation and uneven front; P repeated each set with different ones)
#   set_opts --set overrides applied after scaling (values at the run's scale)
#   fidelity a named bundle of extra overrides (fidelities: below); paper = the paper's settings unchanged
#   delta_end pushed distance at the end [m]: run.duration = delta_end / velocity (velocity of the scaled case)
#   threads  pinned OpenMP thread count of the run (default: threads_by_scale)
name: paper
# Full-scale exceptions of P Sec. 2.2.2, applied after scaling (as cases/full/S1/README.md): mean particle aspect
# ratio one, rigid floe capped at 2 m.
fidelities:
  paper: []
  # the model's knee of the accuracy-speed chart (run.fidelity = "fast": auto step, mid-step beam damping,
  # kinematic far field, exact contact torque; lib/scene/fidelity.cpp). Only the kn-* runs below use it: the
  # knee's confirmation on the paper's S1 scene against ls-S1-s1..s3 (scripts/accuracy-speed --config paper
  # --reference S1 --knobs S1-knee; validation/accuracy-speed/S1/).
  fast: ["run.fidelity=fast"]
threads_by_scale: {lab: 1, full: 8}
# Chunk budget [s] of one local job (scripts/campaign); a Slurm job's budget follows from its time limit instead.
chunk_wall_s: 2400
runs:
  # Lab scale, sets S1-S4 of P Table 1, five repeats each (P Sec. 2.2.1), pushed 10 m (the lab cases' end).
  # Every run at the paper's step: 2e-5 s at lab scale, 2e-5 x sqrt(10) = 6.32e-5 s at full scale (the cases' own
  # step), except full-scale S4: there 6.32e-5 s is 0.98 x the spectral estimate of seed 1 and above those of seeds
  # 2-3 (6.23e-5 s for seed 2), so its runs use run.dt = auto (0.8 x the estimate, ~5.2e-5 s) [I]. Lab S4 runs the
  # paper's step since the spectral estimate (3.04e-5 s; cases/README.md "Time steps"); under the lattice bound of
  # binary e347b1c (1.84e-5 / 3.85e-5 s) the S4 runs had used 1.5e-5 / 3.0e-5 s.
  ls-S1-s1: {set: S1, scale: lab, case: cases/lab/S1/case.toml, lambda: 1, seed: 1, set_opts: [], fidelity: paper, delta_end: 10.0}
  ls-S1-s2: {set: S1, scale: lab, case: cases/lab/S1/case.toml, lambda: 1, seed: 2, set_opts: [], fidelity: paper, delta_end: 10.0}
  ls-S1-s3: {set: S1, scale: lab, case: cases/lab/S1/case.toml, lambda: 1, seed: 3, set_opts: [], fidelity: paper, delta_end: 10.0}
  ls-S1-s4: {set: S1, scale: lab, case: cases/lab/S1/case.toml, lambda: 1, seed: 4, set_opts: [], fidelity: paper, delta_end: 10.0}
  ls-S1-s5: {set: S1, scale: lab, case: cases/lab/S1/case.toml, lambda: 1, seed: 5, set_opts: [], fidelity: paper, delta_end: 10.0}
  # The knee on the paper's S1 scene (issue 14): seeds 1-3 of ls-S1 at run.fidelity = "fast", paired with
  # ls-S1-s1..s3 (the same tessellation and edge); about 1 h of one core each against ~18 h for the paper's step.
  kn-S1-s1: {set: S1-knee, scale: lab, case: cases/lab/S1/case.toml, lambda: 1, seed: 1, set_opts: [], fidelity: fast, delta_end: 10.0}
  kn-S1-s2: {set: S1-knee, scale: lab, case: cases/lab/S1/case.toml, lambda: 1, seed: 2, set_opts: [], fidelity: fast, delta_end: 10.0}
  kn-S1-s3: {set: S1-knee, scale: lab, case: cases/lab/S1/case.toml, lambda: 1, seed: 3, set_opts: [], fidelity: fast, delta_end: 10.0}
  ls-S2-s1: {set: S2, scale: lab, case: cases/lab/S2/case.toml, lambda: 1, seed: 1, set_opts: [], fidelity: paper, delta_end: 10.0}
  ls-S2-s2: {set: S2, scale: lab, case: cases/lab/S2/case.toml, lambda: 1, seed: 2, set_opts: [], fidelity: paper, delta_end: 10.0}
  ls-S2-s3: {set: S2, scale: lab, case: cases/lab/S2/case.toml, lambda: 1, seed: 3, set_opts: [], fidelity: paper, delta_end: 10.0}
  ls-S2-s4: {set: S2, scale: lab, case: cases/lab/S2/case.toml, lambda: 1, seed: 4, set_opts: [], fidelity: paper, delta_end: 10.0}
  ls-S2-s5: {set: S2, scale: lab, case: cases/lab/S2/case.toml, lambda: 1, seed: 5, set_opts: [], fidelity: paper, delta_end: 10.0}
  ls-S3-s1: {set: S3, scale: lab, case: cases/lab/S3/case.toml, lambda: 1, seed: 1, set_opts: [], fidelity: paper, delta_end: 10.0}
  ls-S3-s2: {set: S3, scale: lab, case: cases/lab/S3/case.toml, lambda: 1, seed: 2, set_opts: [], fidelity: paper, delta_end: 10.0}
  ls-S3-s3: {set: S3, scale: lab, case: cases/lab/S3/case.toml, lambda: 1, seed: 3, set_opts: [], fidelity: paper, delta_end: 10.0}
  ls-S3-s4: {set: S3, scale: lab, case: cases/lab/S3/case.toml, lambda: 1, seed: 4, set_opts: [], fidelity: paper, delta_end: 10.0}
  ls-S3-s5: {set: S3, scale: lab, case: cases/lab/S3/case.toml, lambda: 1, seed: 5, set_opts: [], fidelity: paper, delta_end: 10.0}
  ls-S4-s1: {set: S4, scale: lab, case: cases/lab/S4/case.toml, lambda: 1, seed: 1, set_opts: [], fidelity: paper, delta_end: 10.0}
  ls-S4-s2: {set: S4, scale: lab, case: cases/lab/S4/case.toml, lambda: 1, seed: 2, set_opts: [], fidelity: paper, delta_end: 10.0}
  ls-S4-s3: {set: S4, scale: lab, case: cases/lab/S4/case.toml, lambda: 1, seed: 3, set_opts: [], fidelity: paper, delta_end: 10.0}
  ls-S4-s4: {set: S4, scale: lab, case: cases/lab/S4/case.toml, lambda: 1, seed: 4, set_opts: [], fidelity: paper, delta_end: 10.0}
  ls-S4-s5: {set: S4, scale: lab, case: cases/lab/S4/case.toml, lambda: 1, seed: 5, set_opts: [], fidelity: paper, delta_end: 10.0}
  # Full-scale twins (lambda = 10), three repeats per set (P Figs. 6 and A1 show three FS runs for S1 and S4;
  # the same three are listed for S2 and S3 so that Fig. 7 has every set at full scale), pushed 100 m.
  fs-S1-s1: {set: S1-fs, scale: full, case: cases/lab/S1/case.toml, lambda: 10, seed: 1, set_opts: ["ridging.cell_size_ratio=1.0", "ridging.rigid_thickness_max=2.0"], fidelity: paper, delta_end: 100.0}
  fs-S1-s2: {set: S1-fs, scale: full, case: cases/lab/S1/case.toml, lambda: 10, seed: 2, set_opts: ["ridging.cell_size_ratio=1.0", "ridging.rigid_thickness_max=2.0"], fidelity: paper, delta_end: 100.0}
  fs-S1-s3: {set: S1-fs, scale: full, case: cases/lab/S1/case.toml, lambda: 10, seed: 3, set_opts: ["ridging.cell_size_ratio=1.0", "ridging.rigid_thickness_max=2.0"], fidelity: paper, delta_end: 100.0}
  fs-S2-s1: {set: S2-fs, scale: full, case: cases/lab/S2/case.toml, lambda: 10, seed: 1, set_opts: ["ridging.cell_size_ratio=1.0", "ridging.rigid_thickness_max=2.0"], fidelity: paper, delta_end: 100.0}
  fs-S2-s2: {set: S2-fs, scale: full, case: cases/lab/S2/case.toml, lambda: 10, seed: 2, set_opts: ["ridging.cell_size_ratio=1.0", "ridging.rigid_thickness_max=2.0"], fidelity: paper, delta_end: 100.0}
  fs-S2-s3: {set: S2-fs, scale: full, case: cases/lab/S2/case.toml, lambda: 10, seed: 3, set_opts: ["ridging.cell_size_ratio=1.0", "ridging.rigid_thickness_max=2.0"], fidelity: paper, delta_end: 100.0}
  fs-S3-s1: {set: S3-fs, scale: full, case: cases/lab/S3/case.toml, lambda: 10, seed: 1, set_opts: ["ridging.cell_size_ratio=1.0", "ridging.rigid_thickness_max=2.0"], fidelity: paper, delta_end: 100.0}
  fs-S3-s2: {set: S3-fs, scale: full, case: cases/lab/S3/case.toml, lambda: 10, seed: 2, set_opts: ["ridging.cell_size_ratio=1.0", "ridging.rigid_thickness_max=2.0"], fidelity: paper, delta_end: 100.0}
  fs-S3-s3: {set: S3-fs, scale: full, case: cases/lab/S3/case.toml, lambda: 10, seed: 3, set_opts: ["ridging.cell_size_ratio=1.0", "ridging.rigid_thickness_max=2.0"], fidelity: paper, delta_end: 100.0}
  fs-S4-s1: {set: S4-fs, scale: full, case: cases/lab/S4/case.toml, lambda: 10, seed: 1, set_opts: ["run.dt=auto", "ridging.cell_size_ratio=1.0", "ridging.rigid_thickness_max=2.0"], fidelity: paper, delta_end: 100.0}
  fs-S4-s2: {set: S4-fs, scale: full, case: cases/lab/S4/case.toml, lambda: 10, seed: 2, set_opts: ["run.dt=auto", "ridging.cell_size_ratio=1.0", "ridging.rigid_thickness_max=2.0"], fidelity: paper, delta_end: 100.0}
  fs-S4-s3: {set: S4-fs, scale: full, case: cases/lab/S4/case.toml, lambda: 10, seed: 3, set_opts: ["run.dt=auto", "ridging.cell_size_ratio=1.0", "ridging.rigid_thickness_max=2.0"], fidelity: paper, delta_end: 100.0}
  # Extra full-scale runs with h > 1 m (P Sec. 4, Fig. 7): FS material of S1 (E = 270 MPa, sigma_f = 100 kPa) and
  # S4 (E = 3.68 GPa, sigma_f = 370 kPa), the L/h ratio of S1 kept: L = 60 m / 0.95 m x h = 63.158 h. Chosen
  # thicknesses [I]: S1 ice at h = 1.2, 1.5, 2.0, 2.5, 3.0 m (Fig. 7's axis reaches 3.3 m; the points of the
  # synthetic placeholder), S4 ice at 1.5 and 2.5 m; one seed each (P does not say how many). Floe length 200 m
  # (the twins'), pushed 100 m. The material law follows the thickness as in the twins: G_f = sigma_f^2 (1.5 h) / E
  # and k_V = E / (1.5 h) (model.md 3.5 option B, 4.3, evaluated at the FS values), since the twin keeps the lab
  # rule scaled; rigid floe 2 h (the 2 m cap of P Sec. 2.2.2 would make it thinner than the ice: [I], within
  # Hopkins' 2.5-5 h range of P Sec. 2.2.1 only at its lower end).
  fs-S1x-h1.2: {set: S1x, scale: full, case: cases/lab/S1/case.toml, lambda: 10, seed: 1, set_opts: ["ridging.cell_size_ratio=1.0", "ridging.rigid_thickness_max=2.4", "ridging.h=1.2", "ridging.floe_width=75.7895", "ice.G_f=66.6667", "contact.stiffness=1.5e+08"], fidelity: paper, delta_end: 100.0}
  fs-S1x-h1.5: {set: S1x, scale: full, case: cases/lab/S1/case.toml, lambda: 10, seed: 1, set_opts: ["ridging.cell_size_ratio=1.0", "ridging.rigid_thickness_max=3", "ridging.h=1.5", "ridging.floe_width=94.7368", "ice.G_f=83.3333", "contact.stiffness=1.2e+08"], fidelity: paper, delta_end: 100.0}
  fs-S1x-h2: {set: S1x, scale: full, case: cases/lab/S1/case.toml, lambda: 10, seed: 1, set_opts: ["ridging.cell_size_ratio=1.0", "ridging.rigid_thickness_max=4", "ridging.h=2", "ridging.floe_width=126.3158", "ice.G_f=111.111", "contact.stiffness=9e+07"], fidelity: paper, delta_end: 100.0}
  fs-S1x-h2.5: {set: S1x, scale: full, case: cases/lab/S1/case.toml, lambda: 10, seed: 1, set_opts: ["ridging.cell_size_ratio=1.0", "ridging.rigid_thickness_max=5", "ridging.h=2.5", "ridging.floe_width=157.8947", "ice.G_f=138.889", "contact.stiffness=7.2e+07"], fidelity: paper, delta_end: 100.0}
  fs-S1x-h3: {set: S1x, scale: full, case: cases/lab/S1/case.toml, lambda: 10, seed: 1, set_opts: ["ridging.cell_size_ratio=1.0", "ridging.rigid_thickness_max=6", "ridging.h=3", "ridging.floe_width=189.4737", "ice.G_f=166.667", "contact.stiffness=6e+07"], fidelity: paper, delta_end: 100.0}
  fs-S4x-h1.5: {set: S4x, scale: full, case: cases/lab/S4/case.toml, lambda: 10, seed: 1, set_opts: ["ridging.cell_size_ratio=1.0", "ridging.rigid_thickness_max=3", "ridging.h=1.5", "ridging.floe_width=94.7368", "ice.G_f=83.7024", "contact.stiffness=1.63556e+09"], fidelity: paper, delta_end: 100.0}
  fs-S4x-h2.5: {set: S4x, scale: full, case: cases/lab/S4/case.toml, lambda: 10, seed: 1, set_opts: ["ridging.cell_size_ratio=1.0", "ridging.rigid_thickness_max=5", "ridging.h=2.5", "ridging.floe_width=157.8947", "ice.G_f=139.504", "contact.stiffness=9.81333e+08"], fidelity: paper, delta_end: 100.0}
  # Ridge-length pair (P Sec. 4): h = 0.95 m (FS S1), L = 10 m against L = 60 m. L = 60 m is the FS S1 twin itself
  # (fs-S1-s1..s3 above, not run twice); L = 10 m: three seeds, everything else as the twin.
  fs-S1-L10-s1: {set: L10, scale: full, case: cases/lab/S1/case.toml, lambda: 10, seed: 1, set_opts: ["ridging.cell_size_ratio=1.0", "ridging.rigid_thickness_max=2.0", "ridging.floe_width=10.0"], fidelity: paper, delta_end: 100.0}
  fs-S1-L10-s2: {set: L10, scale: full, case: cases/lab/S1/case.toml, lambda: 10, seed: 2, set_opts: ["ridging.cell_size_ratio=1.0", "ridging.rigid_thickness_max=2.0", "ridging.floe_width=10.0"], fidelity: paper, delta_end: 100.0}
  fs-S1-L10-s3: {set: L10, scale: full, case: cases/lab/S1/case.toml, lambda: 10, seed: 3, set_opts: ["ridging.cell_size_ratio=1.0", "ridging.rigid_thickness_max=2.0", "ridging.floe_width=10.0"], fidelity: paper, delta_end: 100.0}

# ridgedem analyze per set: the runs of each, options, and the figure-data folder it fills (paper/data/<dir>, names
# as the synthetic placeholders in paper/data/synthetic/). Windows (model.md 7.2): FS 10 m running mean, 20 m slope
# intervals, phase II from 40 m; lab the same / lambda (1 m, 2 m, 4 m).
figure_data_dir: paper/data/campaign
analyses:
  fig3_S1:
    runs: [ls-S1-s1, ls-S1-s2, ls-S1-s3, ls-S1-s4, ls-S1-s5]
    options: ["--phase-window", "1", "--slope-interval", "2", "--phase-start", "4"]
  fig3_S4:
    runs: [ls-S4-s1, ls-S4-s2, ls-S4-s3, ls-S4-s4, ls-S4-s5]
    options: ["--phase-window", "1", "--slope-interval", "2", "--phase-start", "4"]
  fig4_S2:
    runs: [ls-S2-s1, ls-S2-s2, ls-S2-s3, ls-S2-s4, ls-S2-s5]
    options: ["--phase-window", "1", "--slope-interval", "2", "--phase-start", "4"]
  ls_S3:
    runs: [ls-S3-s1, ls-S3-s2, ls-S3-s3, ls-S3-s4, ls-S3-s5]
    options: ["--phase-window", "1", "--slope-interval", "2", "--phase-start", "4"]
  figA1_S1:
    runs: [ls-S1-s1, ls-S1-s2, ls-S1-s3, ls-S1-s4, ls-S1-s5, fs-S1-s1, fs-S1-s2, fs-S1-s3]
    options: ["--upscale", "--lambda", "10", "--phase-window", "10", "--slope-interval", "20", "--phase-start", "40"]
  figA1_S4:
    runs: [ls-S4-s1, ls-S4-s2, ls-S4-s3, ls-S4-s4, ls-S4-s5, fs-S4-s1, fs-S4-s2, fs-S4-s3]
    options: ["--upscale", "--lambda", "10", "--phase-window", "10", "--slope-interval", "20", "--phase-start", "40"]
  fig7_fs:
    runs: [fs-S1-s1, fs-S1-s2, fs-S1-s3, fs-S2-s1, fs-S2-s2, fs-S2-s3, fs-S3-s1, fs-S3-s2, fs-S3-s3, fs-S4-s1, fs-S4-s2, fs-S4-s3, fs-S1x-h1.2, fs-S1x-h1.5, fs-S1x-h2, fs-S1x-h2.5, fs-S1x-h3, fs-S4x-h1.5, fs-S4x-h2.5]
    options: ["--thickness-ensemble", "--phase-start", "40"]
  fig7_ls_up:
    runs: [ls-S1-s1, ls-S1-s2, ls-S1-s3, ls-S1-s4, ls-S1-s5, ls-S2-s1, ls-S2-s2, ls-S2-s3, ls-S2-s4, ls-S2-s5, ls-S3-s1, ls-S3-s2, ls-S3-s3, ls-S3-s4, ls-S3-s5, ls-S4-s1, ls-S4-s2, ls-S4-s3, ls-S4-s4, ls-S4-s5]
    options: ["--thickness-ensemble", "--upscale", "--lambda", "10", "--phase-start", "40"]
  ridge_length_L10:
    runs: [fs-S1-L10-s1, fs-S1-L10-s2, fs-S1-L10-s3]
    options: ["--phase-window", "10", "--slope-interval", "20", "--phase-start", "40"]
  ridge_length_L60:
    runs: [fs-S1-s1, fs-S1-s2, fs-S1-s3]
    options: ["--phase-window", "10", "--slope-interval", "20", "--phase-start", "40"]
# Exports for Fig. 2 (P: a full-scale S1 run at delta = 20 and 60 m; FS snapshots every 5 sqrt(10) s = 2.5 m).
exports:
  fig2:
    run: fs-S1-s1
    snapshots: {"20": 8, "60": 24}
# The figures (scripts/figures over figure_data_dir) once every analysis is there. fig2.gp plots the mini run
# (paper/data/mini/fig2), so the FS export above waits for fig2.gp to take a data folder.
figures_read_data_dir: true
figures:
  fig3: [fig3_S1, fig3_S4]
  fig4: [fig3_S1, fig4_S2]
  fig5: [fig3_S1, fig4_S2]
  fig6: [figA1_S1, figA1_S4]
  fig7: [fig7_fs, fig7_ls_up]
  figA1: [figA1_S1, figA1_S4]
