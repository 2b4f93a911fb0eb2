# Fig. 7 — F̄_II/L (δ > 40 m) of each full-scale run against h with the linear fit; lab-scale runs upscaled (Eq. 3)
# as additional information. Data: SYNTHETIC placeholders data/synthetic/fig7_fs/ (thickness_points.csv,
# thickness_fit.gp) and data/synthetic/fig7_ls_up/thickness_points.csv, written by
#   ridgedem analyze --synthetic paper --out paper/data/synthetic
# With real runs: ridgedem analyze <FS results> --thickness-ensemble --phase-start 40 --out paper/data/fig7_fs
name = 'fig7'; wcm = 12.0; hcm = 9.0
load 'common.gp'
load D.'fig7_fs/thickness_fit.gp'
set title 'SYNTHETIC placeholder data (not simulation results)' font ',10'
set xlabel 'Ice thickness, h [m]'
set ylabel 'Mean ridging force per length, F_{II}/L [kN/m]'
set xrange [0:3.3]; set yrange [0:*]
set key top left
set label 1 sprintf("linear: r = %.4f\nh^{3/2}: r = %.4f\npower law: p = %.3f [%.3f, %.3f] (95 %%)", r_linear, r_32, p_power, p_lo, p_hi) at graph 0.45, graph 0.22 font ',9'
plot a_linear*x/1e3 + b_linear/1e3 w l ls 3 title 'linear fit (FS)', \
     a_32*x**1.5/1e3 w l lc rgb '#7f7f7f' dt 4 lw 1 title 'h^{3/2} fit (FS)', \
     D.'fig7_fs/thickness_points.csv' u 6:($11/1e3) w p pt 7 ps 0.9 lc rgb '#1f5fa8' title 'FS runs', \
     D.'fig7_ls_up/thickness_points.csv' u 6:($11/1e3) w p pt 6 ps 0.8 lc rgb '#d98c1f' title 'LS runs, upscaled (Eq. 3)'
