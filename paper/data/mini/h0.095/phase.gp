# ridgedem analyze (ridgedem 0.1.0, commit 5b448de3fe0e): ridgedem analyze /work/runs/mini/h0.095_s1.h5 /work/runs/mini/h0.095_s2.h5 --out /work/main/paper/data/mini/h0.095 --phase-window 0.2 --slope-interval 0.4 --phase-start 0.8
delta_II = 0.8  # [m]
F_II = 148.2459084  # [N]
F_II_std = 34.15268936  # [N] over delta
F_II_std_rep = 7.081870493  # [N] over repeats
