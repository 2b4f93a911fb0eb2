# ridgedem analyze (ridgedem 0.1.0, commit 5b448de3fe0e): ridgedem analyze /work/runs/mini/h0.05_s1.h5 /work/runs/mini/h0.05_s2.h5 --out /work/main/paper/data/mini/h0.05 --phase-window 0.2 --slope-interval 0.4 --phase-start 0.8
delta_II = 0.8  # [m]
F_II = 61.13883516  # [N]
F_II_std = 9.529099439  # [N] over delta
F_II_std_rep = 2.811601125  # [N] over repeats
