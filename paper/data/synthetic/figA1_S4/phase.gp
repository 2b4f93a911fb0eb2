# ridgedem analyze (ridgedem 0.1.0, commit 53f48ff570b6): ridgedem analyze --synthetic paper (in-memory runs incl. profiles); equivalent to ridgedem analyze records/ls_S4_r*.csv records/fs_S4_r*.csv --upscale
# SYNTHETIC placeholder data (generated, not simulated)
delta_II = 40  # [m]
F_II = 80212.69298  # [N]
F_II_std = 3541.942955  # [N] over delta
F_II_std_rep = 1898.573129  # [N] over repeats
