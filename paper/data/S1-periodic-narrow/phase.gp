# ridgedem analyze (ridgedem 0.1.0, commit 346ee2cfa7e8): ridgedem analyze /work/runs/S1p/s1/result.h5 /work/runs/S1p/s2/result.h5 --phase-start 4 --out paper/data/S1-periodic-narrow
delta_II = 4  # [m]
F_II = 301.462143  # [N]
F_II_std = 51.79215632  # [N] over delta
F_II_std_rep = 12.96316158  # [N] over repeats
