# ridgedem analyze (ridgedem 0.1.0, commit 5b448de3fe0e): ridgedem analyze /work/runs/mini/h0.05_s1.h5 /work/runs/mini/h0.05_s2.h5 /work/runs/mini/h0.065_s1.h5 /work/runs/mini/h0.065_s2.h5 /work/runs/mini/h0.08_s1.h5 /work/runs/mini/h0.08_s2.h5 /work/runs/mini/h0.095_s1.h5 /work/runs/mini/h0.095_s2.h5 /work/runs/mini/h0.11_s1.h5 /work/runs/mini/h0.11_s2.h5 --thickness-ensemble --phase-start 0.8 --phase-window 0.2 --slope-interval 0.4 --out /work/main/paper/data/mini/thickness
a_origin = 1003.562807  # [N/m^2]
a_linear = 1241.548736  # [N/m^2]
b_linear = -20.37754518  # [N/m]
a_32 = 3337.404059  # [N/m^2.5]
c_power = 1891.182993  # [N/m^(1+p)]
p_power = 1.261739358
p_lo = 1.133109387
p_hi = 1.39036933
r_origin = 0.9954793722
r_linear = 0.9954793722
r_32 = 0.991996721
r_power = 0.9940407317
