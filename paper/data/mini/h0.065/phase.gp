# ridgedem analyze (ridgedem 0.1.0, commit 5b448de3fe0e): ridgedem analyze /work/runs/mini/h0.065_s1.h5 /work/runs/mini/h0.065_s2.h5 --out /work/main/paper/data/mini/h0.065 --phase-window 0.2 --slope-interval 0.4 --phase-start 0.8
delta_II = 0.8  # [m]
F_II = 91.06556397  # [N]
F_II_std = 14.01018817  # [N] over delta
F_II_std_rep = 2.000029858  # [N] over repeats
