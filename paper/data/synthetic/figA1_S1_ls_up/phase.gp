# ridgedem analyze (ridgedem 0.1.0, commit 53f48ff570b6): ridgedem analyze --synthetic paper (in-memory runs incl. profiles); equivalent to ridgedem analyze records/ls_S1_r*.csv --upscale
# SYNTHETIC placeholder data (generated, not simulated)
delta_II = 40  # [m]
F_II = 160380.1296  # [N]
F_II_std = 7320.43874  # [N] over delta
F_II_std_rep = 2630.799017  # [N] over repeats
