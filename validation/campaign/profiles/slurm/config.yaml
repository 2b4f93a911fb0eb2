# Profile slurm: snakemake 7's native Slurm support (`--slurm`; not `--executor slurm`, which needs snakemake 8).
# Each run is one sbatch job that asks --cpus-per-task = the run's pinned threads, --mem and -t from the cost
# model (Snakefile: slurm_mem_mb, slurm_runtime_min), and gets --signal=B:TERM@120 (resources.slurm_extra). The run
# stops itself at the time limit minus slurm.stop_margin_s (its --wall-budget) and checkpoints; an unfinished run
# fails its job (exit 3) and the next invocation of scripts/campaign --profile slurm submits its next chunk.
# Partition/account: add e.g. default-resources: [slurm_partition=cpu, slurm_account=myproject] below.
slurm: true
jobs: 100
keep-going: true
rerun-incomplete: true
rerun-triggers: [mtime]
printshellcmds: true
latency-wait: 60
# Analyses and exports run as small jobs too.
default-resources: [runtime=60, mem_mb=4000]
