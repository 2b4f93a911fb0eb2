# Fig. 5 — normalised ridge width W* = W/h and depth D* = D/h against δ, sets S1 and S2 (lab scale), mean ± std
# over 3 lines × 5 repeats; dashed: the phase change. Data: SYNTHETIC placeholders data/synthetic/fig3_S1/keel.csv,
# data/synthetic/fig4_S2/keel.csv and phase.gp beside them, written by ridgedem analyze --synthetic paper
# With real runs: ridgedem analyze <5 results of the set, with /profiles at several δ> --out paper/data/<dir>
name = 'fig5'; wcm = 17.0; hcm = 7.0
load 'common.gp'
set multiplot layout 1,2 title 'SYNTHETIC placeholder data (not simulation results)' font ',10'
do for [q=1:2] {
  set title (q == 1 ? 'Normalised width W^* = W/h' : 'Normalised depth D^* = D/h')
  set xlabel 'Distance of ice pushed, δ [m]'
  set ylabel (q == 1 ? 'W^* [-]' : 'D^* [-]')
  set xrange [0:10.5]; set yrange [0:*]; set offsets 0, 0, graph 0.15, 0
  set key top left
  col = (q == 1 ? 8 : 6)
  load D.'fig3_S1/phase.gp'
  set arrow 1 from delta_II, graph 0 to delta_II, graph 1 nohead ls 3
  plot D.'fig3_S1/keel.csv' u 1:col:col+1 w yerrorlines ls 5 pt 7 ps 0.6 title 'S1', \
       D.'fig4_S2/keel.csv' u 1:col:col+1 w yerrorlines lc rgb '#d98c1f' lw 1.5 pt 5 ps 0.6 title 'S2', \
       NaN w l ls 3 title 'phase change (S1)'
  unset arrow 1
}
unset multiplot
