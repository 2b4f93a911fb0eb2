# ridgedem analyze (ridgedem 0.1.0, commit 53f48ff570b6): ridgedem analyze --synthetic paper (in-memory runs incl. profiles); equivalent to ridgedem analyze records/ls_S1_r*.csv records/fs_S1_r*.csv --upscale
# SYNTHETIC placeholder data (generated, not simulated)
delta_II = 40  # [m]
F_II = 162102.0962  # [N]
F_II_std = 5607.891832  # [N] over delta
F_II_std_rep = 3115.143447  # [N] over repeats
