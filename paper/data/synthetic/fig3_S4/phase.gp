# ridgedem analyze (ridgedem 0.1.0, commit 53f48ff570b6): ridgedem analyze --synthetic paper (in-memory runs incl. profiles); equivalent to ridgedem analyze records/ls_S4_r*.csv
# SYNTHETIC placeholder data (generated, not simulated)
delta_II = 4  # [m]
F_II = 79.20451264  # [N]
F_II_std = 4.373221428  # [N] over delta
F_II_std_rep = 1.556266992  # [N] over repeats
