# Fig. 3 — F–δ of lab-scale sets S1 and S4: all repeats, their mean, the phase change (Appendix A).
# Data: SYNTHETIC placeholders, data/synthetic/fig3_S{1,4}/ (records.csv, set_mean.csv, phase.gp), written by
#   ridgedem analyze --synthetic paper --out paper/data/synthetic
# With real runs: ridgedem analyze <S1 repeats: 5 lab-scale results> --out paper/data/fig3_S1  (same for S4)
name = 'fig3'; wcm = 17.0; hcm = 7.0
load 'common.gp'
set multiplot layout 1,2 title 'SYNTHETIC placeholder data (not simulation results)' font ',10'
do for [s in 'S1 S4'] {
  load D.'fig3_'.s.'/phase.gp'
  set title sprintf('%s (lab scale): F_{II} = %.0f ± %.0f N', s, F_II, F_II_std)
  set xlabel 'Distance of ice pushed, δ [m]'
  set ylabel 'Ridging force, F [N]'
  set xrange [0:10]
  set yrange [0:*]; set offsets 0, 0, graph 0.3, 0
  set arrow 1 from delta_II, graph 0 to delta_II, graph 1 nohead ls 3 front
  set key top left
  plot for [i=2:6] D.'fig3_'.s.'/records.csv' u 1:i w l ls 1 title (i==2 ? 'runs (5 repeats)' : ''), \
       D.'fig3_'.s.'/set_mean.csv' u 1:2 w l ls 2 title 'set mean', \
       NaN w l ls 3 title sprintf('phase change, δ = %.1f m', delta_II)
  unset arrow 1
}
unset multiplot
