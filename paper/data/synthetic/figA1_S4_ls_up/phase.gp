# ridgedem analyze (ridgedem 0.1.0, commit 53f48ff570b6): ridgedem analyze --synthetic paper (in-memory runs incl. profiles); equivalent to ridgedem analyze records/ls_S4_r*.csv --upscale
# SYNTHETIC placeholder data (generated, not simulated)
delta_II = 40  # [m]
F_II = 79193.09545  # [N]
F_II_std = 4356.772054  # [N] over delta
F_II_std_rep = 1556.266992  # [N] over repeats
