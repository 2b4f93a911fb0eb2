# Profile local: jobs on this machine (scripts/campaign --profile local, the default). Each run's chunk works for
# at most the config's chunk_wall_s; an unfinished run fails its job (exit 3) and the next invocation continues it.
cores: 2
keep-going: true
rerun-incomplete: true
# Re-run a job only when an input is newer than its output: not when the Snakefile, params or the software change
# (a finished run must never be redone because a rule's text was edited).
rerun-triggers: [mtime]
printshellcmds: true
