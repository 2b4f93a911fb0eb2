# ridgedem analyze (ridgedem 0.1.0, commit d56160ef133a): ridgedem analyze h0.11-s1/result.h5 h0.11-s2/result.h5 --out analysis/h0.11 --phase-window 0.2 --slope-interval 0.4 --phase-start 0.8
delta_II = 0.8  # [m]
F_II = 172.5240423  # [N]
F_II_std = 33.10842739  # [N] over delta
F_II_std_rep = 5.115401334  # [N] over repeats
