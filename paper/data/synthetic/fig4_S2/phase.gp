# ridgedem analyze (ridgedem 0.1.0, commit 53f48ff570b6): ridgedem analyze --synthetic paper (in-memory runs incl. profiles); equivalent to ridgedem analyze <S2 results with profiles>
# SYNTHETIC placeholder data (generated, not simulated)
delta_II = 4  # [m]
F_II = 150.2069751  # [N]
F_II_std = 9.086452246  # [N] over delta
F_II_std_rep = 2.105653831  # [N] over repeats
