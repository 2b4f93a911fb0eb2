# ridgedem analyze (ridgedem 0.1.0, commit 53f48ff570b6): ridgedem analyze --synthetic paper (in-memory runs incl. profiles); equivalent to ridgedem analyze records/fs_S1_r*.csv
# SYNTHETIC placeholder data (generated, not simulated)
delta_II = 40  # [m]
F_II = 164972.0407  # [N]
F_II_std = 10826.62813  # [N] over delta
F_II_std_rep = 595.3267673  # [N] over repeats
