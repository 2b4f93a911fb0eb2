# ridgedem analyze (ridgedem 0.1.0, commit d56160ef133a): ridgedem analyze h0.08-s1/result.h5 h0.08-s2/result.h5 --out analysis/h0.08 --phase-window 0.2 --slope-interval 0.4 --phase-start 0.8
delta_II = 0.8  # [m]
F_II = 110.8335546  # [N]
F_II_std = 24.33999966  # [N] over delta
F_II_std_rep = 3.058563059  # [N] over repeats
