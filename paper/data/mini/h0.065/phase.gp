# ridgedem analyze (ridgedem 0.1.0, commit d56160ef133a): ridgedem analyze h0.065-s1/result.h5 h0.065-s2/result.h5 --out analysis/h0.065 --phase-window 0.2 --slope-interval 0.4 --phase-start 0.8
delta_II = 0.8  # [m]
F_II = 88.05268131  # [N]
F_II_std = 17.25277221  # [N] over delta
F_II_std_rep = 0.950986132  # [N] over repeats
