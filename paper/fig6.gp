# Fig. 6 — F–δ of full-scale runs (3) and lab-scale runs upscaled with Eq. 3 (5; F × λ³, δ × λ, λ = 10), sets S1
# and S4; dashed: the phase change of the combined set. Data: SYNTHETIC placeholders data/synthetic/figA1_S{1,4}/
# (records.csv columns 2–6 = upscaled lab runs, 7–9 = full-scale runs; phase.gp), written by
#   ridgedem analyze --synthetic paper --out paper/data/synthetic
# With real runs: ridgedem analyze <5 LS results> <3 FS results> --upscale --out paper/data/figA1_S1
name = 'fig6'; wcm = 17.0; hcm = 7.0
load 'common.gp'
set multiplot layout 1,2 title 'SYNTHETIC placeholder data (not simulation results)' font ',10'
do for [s in 'S1 S4'] {
  load D.'figA1_'.s.'/phase.gp'
  set title sprintf('%s (full scale)', s)
  set xlabel 'Distance of ice pushed, δ [m]'
  set ylabel 'Ridging force, F [MN]'
  set xrange [0:100]; set yrange [0:*]; set offsets 0, 0, graph 0.3, 0
  set key top left
  set arrow 1 from delta_II, graph 0 to delta_II, graph 1 nohead ls 3 front
  plot for [i=2:6] D.'figA1_'.s.'/records.csv' u 1:(column(i)/1e6) w l ls 1 title (i==2 ? 'LS upscaled (5)' : ''), \
       for [i=7:9] '' u 1:(column(i)/1e6) w l ls 4 lw 1.4 title (i==7 ? 'FS (3)' : ''), \
       NaN w l ls 3 title sprintf('phase change, δ = %.0f m', delta_II)
  unset arrow 1
}
unset multiplot
