# Fig. A1 — running mean and slope ΔF/Δδ of the combined F–δ records (5 LS upscaled + 3 FS) of S1 and S4, with
# the phase change and F̄_II ± STD. Data: SYNTHETIC placeholders data/synthetic/figA1_S{1,4}/ (records.csv,
# set_mean.csv, intervals.csv, phase.gp), written by ridgedem analyze --synthetic paper --out paper/data/synthetic
# With real runs: ridgedem analyze <5 LS results> <3 FS results> --upscale --out paper/data/figA1_S1
name = 'figA1'; wcm = 17.0; hcm = 12.0
load 'common.gp'
set multiplot layout 2,2 title 'SYNTHETIC placeholder data (not simulation results)' font ',10'
do for [s in 'S1 S4'] {
  load D.'figA1_'.s.'/phase.gp'
  set title sprintf('%s: F_{II} = %.0f ± %.0f kN (STD over δ)', s, F_II/1e3, F_II_std/1e3)
  set xlabel 'Distance of ice pushed, δ [m]'
  set ylabel 'F [MN]'
  set xrange [0:100]; set yrange [0:*]; set offsets 0, 0, graph 0.3, 0
  set key top left
  set arrow 1 from delta_II, graph 0 to delta_II, graph 1 nohead ls 3 front
  plot for [i=2:9] D.'figA1_'.s.'/records.csv' u 1:(column(i)/1e6) w l ls 1 title (i==2 ? 'LS upscaled (5) and FS (3)' : ''), \
       D.'figA1_'.s.'/set_mean.csv' u 1:($4/1e6) w l ls 2 title 'running mean (10 m)', \
       NaN w l ls 3 title sprintf('phase change, δ = %.0f m', delta_II)
  unset arrow 1
}
do for [s in 'S1 S4'] {
  load D.'figA1_'.s.'/phase.gp'
  set title sprintf('%s: slope of the running mean', s)
  set xlabel 'Distance of ice pushed, δ [m]'
  set ylabel 'ΔF/Δδ [kN/m]'
  set xrange [0:100]; set yrange [*:*]; set offsets 0, 0, graph 0.1, graph 0.1
  set key top right
  set arrow 1 from delta_II, graph 0 to delta_II, graph 1 nohead ls 3 front
  plot D.'figA1_'.s.'/set_mean.csv' u 1:($5/1e3) w l ls 6 title 'sliding 20 m slope', \
       D.'figA1_'.s.'/intervals.csv' u 3:($4/1e3) w p pt 7 ps 0.8 lc rgb '#1f5fa8' title '20 m intervals', \
       0 w l lc rgb 'black' lw 0.5 notitle
  unset arrow 1
}
unset multiplot
