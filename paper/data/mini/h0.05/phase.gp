# ridgedem analyze (ridgedem 0.1.0, commit cfc7fb086573): ridgedem analyze h0.05-s1/result.h5 h0.05-s2/result.h5 --out analysis/h0.05 --phase-window 0.2 --slope-interval 0.4 --phase-start 0.8
delta_II = 0.8  # [m]
F_II = 58.81707243  # [N]
F_II_std = 12.10687193  # [N] over delta
F_II_std_rep = 0.7287733717  # [N] over repeats
