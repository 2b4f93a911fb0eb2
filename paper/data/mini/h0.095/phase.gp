# ridgedem analyze (ridgedem 0.1.0, commit cfc7fb086573): ridgedem analyze h0.095-s1/result.h5 h0.095-s2/result.h5 --out analysis/h0.095 --phase-window 0.2 --slope-interval 0.4 --phase-start 0.8
delta_II = 0.8  # [m]
F_II = 148.0658216  # [N]
F_II_std = 27.23482091  # [N] over delta
F_II_std_rep = 6.33490948  # [N] over repeats
