# ridgedem analyze (ridgedem 0.1.0, commit d56160ef133a): ridgedem analyze h0.05-s1/result.h5 h0.05-s2/result.h5 --out analysis/h0.05 --phase-window 0.2 --slope-interval 0.4 --phase-start 0.8
delta_II = 0.8  # [m]
F_II = 60.89974596  # [N]
F_II_std = 11.02875403  # [N] over delta
F_II_std_rep = 1.632215611  # [N] over repeats
