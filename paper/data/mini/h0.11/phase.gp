# ridgedem analyze (ridgedem 0.1.0, commit cfc7fb086573): ridgedem analyze h0.11-s1/result.h5 h0.11-s2/result.h5 --out analysis/h0.11 --phase-window 0.2 --slope-interval 0.4 --phase-start 0.8
delta_II = 0.8  # [m]
F_II = 175.9190314  # [N]
F_II_std = 34.18276089  # [N] over delta
F_II_std_rep = 5.173550773  # [N] over repeats
