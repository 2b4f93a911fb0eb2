# Fig. R — the first real lab-scale S1 runs past the paper's phase change (beyond the paper's figures, in the
# form of its Fig. 3 and A1): set S1 (Tables 1–2) on a REDUCED domain — periodic along the ridge with period
# 1.5 m instead of the 6 m floe between side floes, floe length 14 m instead of 20 m — two seeds, one thread each.
# (a) F/L of both runs, the set mean and its running mean (1 m window = the paper's 10 m at full scale), with
# phase II taken from δ = 4 m as the paper does for Fig. 7 (40 m at full scale; the automatic criterion,
# slope < 0.15 × the initial slope, is not met by δ = 10 m: F keeps rising slowly); (b) the slope of the running mean on 2 m intervals (the paper's 20 m / λ).
# Data: data/S1-periodic-narrow/ (records.csv, set_mean.csv, intervals.csv, phase.gp), written by
#   ridgedem analyze RUNS/s1/result.h5 RUNS/s2/result.h5 (RUNS: the run folder; the data files
#   record the absolute paths of the original runs as provenance) --phase-start 4 --out paper/data/S1-periodic-narrow
# (validation/lab-S1-periodic-narrow/README.md has the run commands, binary, wall times).
name = 'figR'; wcm = 17.0; hcm = 7.0
load 'common.gp'
R = 'data/S1-periodic-narrow/'
load R.'phase.gp'
L = 1.5  # ridge length (period) [m]
set multiplot layout 1,2 title 'Set S1, lab scale, reduced periodic domain (1.5 m period): real runs' font ',10'
set title sprintf('(a) F̄_{II}/L = %.0f ± %.0f N/m (δ > %.1f m)', F_II / L, F_II_std / L, delta_II)
set xlabel 'Distance of ice pushed, δ [m]'
set ylabel 'Ridging force per ridge length, F/L [N/m]'
set xrange [0:*]; set yrange [0:*]; set offsets 0, 0, graph 0.25, 0
set arrow 1 from delta_II, graph 0 to delta_II, graph 1 nohead ls 3 front
set key top left font ',8'
plot R.'records.csv' u 1:($2 / L) w l lc rgb '#9fb7d6' lw 0.4 title 'seed 1', \
     R.'records.csv' u 1:($3 / L) w l lc rgb '#d9a8a0' lw 0.4 title 'seed 2', \
     R.'set_mean.csv' u 1:($4 / L) w l ls 2 title 'set mean, running mean (1 m)', \
     NaN w l ls 3 title sprintf('phase II from δ = %.0f m (imposed, the paper''s 40 m / λ)', delta_II)
unset arrow 1
set title '(b) slope of the running mean on 2 m intervals'
unset key
set ylabel 'ΔF/Δδ per ridge length [N/m^2]'
set yrange [*:*]; set offsets 0, 0, 0, 0
set arrow 1 from delta_II, graph 0 to delta_II, graph 1 nohead ls 3 front
plot R.'intervals.csv' u 3:($4 / L) w lp ls 2 pt 7 ps 0.4 notitle, 0 w l lc rgb '#888888' dt 2 notitle
unset arrow 1
unset multiplot
