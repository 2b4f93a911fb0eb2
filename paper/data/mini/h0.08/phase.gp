# ridgedem analyze (ridgedem 0.1.0, commit cfc7fb086573): ridgedem analyze h0.08-s1/result.h5 h0.08-s2/result.h5 --out analysis/h0.08 --phase-window 0.2 --slope-interval 0.4 --phase-start 0.8
delta_II = 0.8  # [m]
F_II = 120.2445266  # [N]
F_II_std = 23.35275321  # [N] over delta
F_II_std_rep = 2.243571888  # [N] over repeats
