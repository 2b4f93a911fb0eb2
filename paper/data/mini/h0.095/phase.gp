# ridgedem analyze (ridgedem 0.1.0, commit d56160ef133a): ridgedem analyze h0.095-s1/result.h5 h0.095-s2/result.h5 --out analysis/h0.095 --phase-window 0.2 --slope-interval 0.4 --phase-start 0.8
delta_II = 0.8  # [m]
F_II = 146.662538  # [N]
F_II_std = 28.56477745  # [N] over delta
F_II_std_rep = 18.07141659  # [N] over repeats
