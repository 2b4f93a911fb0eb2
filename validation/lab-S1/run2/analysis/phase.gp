# ridgedem analyze (ridgedem 0.1.0, commit 5b448de3fe0e): ridgedem analyze /work/runs/S1c/result.h5 --out run2/analysis
delta_II = nan  # [m]
F_II = nan  # [N]
F_II_std = nan  # [N] over delta
F_II_std_rep = nan  # [N] over repeats
