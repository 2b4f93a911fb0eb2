# ridgedem analyze (ridgedem 0.1.0, commit 53f48ff570b6): ridgedem analyze --synthetic paper (in-memory runs incl. profiles); equivalent to ridgedem analyze records/fs_S4_r*.csv
# SYNTHETIC placeholder data (generated, not simulated)
delta_II = 40  # [m]
F_II = 81912.0222  # [N]
F_II_std = 5470.229113  # [N] over delta
F_II_std_rep = 917.3703369  # [N] over repeats
