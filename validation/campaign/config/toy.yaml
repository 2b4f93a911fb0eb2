# validation/campaign/config/toy.yaml — a two-run toy campaign for the workflow's own checks (scripts/slurm-selftest,
# the local chunked demo in README.md): the mini case (cases/mini) pushed 0.4 m (2 s), seeds 1 and 2. No analyses
# (too short for phases), no figure data.
name: toy
fidelities:
  paper: []
threads_by_scale: {lab: 1, full: 1}
chunk_wall_s: 2400
figure_data_dir: null
runs:
  toy-s1: {set: toy, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 1, set_opts: [], fidelity: paper, delta_end: 0.4}
  toy-s2: {set: toy, scale: lab, case: cases/mini/case.toml, lambda: 1, seed: 2, set_opts: [], fidelity: paper, delta_end: 0.4}
