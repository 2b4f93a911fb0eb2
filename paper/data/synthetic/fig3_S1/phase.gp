# ridgedem analyze (ridgedem 0.1.0, commit 53f48ff570b6): ridgedem analyze --synthetic paper (in-memory runs incl. profiles); equivalent to ridgedem analyze records/ls_S1_r*.csv
# SYNTHETIC placeholder data (generated, not simulated)
delta_II = 4  # [m]
F_II = 160.3688009  # [N]
F_II_std = 7.350067356  # [N] over delta
F_II_std_rep = 2.630799017  # [N] over repeats
