# Fig. 4 — mean ridge profiles (lines centred on their deepest keel point, rigid-floe thickness removed) with the
# standard deviation over 3 lines × 5 repeats as a band; sets S1 and S2 (lab scale, last snapshot δ = 10 m).
# Data: SYNTHETIC placeholders data/synthetic/fig3_S1/mean_profile.csv and data/synthetic/fig4_S2/mean_profile.csv,
#   written by ridgedem analyze --synthetic paper --out paper/data/synthetic
# With real runs: ridgedem analyze <5 results of the set, with /profiles> --out paper/data/<dir>
name = 'fig4'; wcm = 17.0; hcm = 7.0
load 'common.gp'
set multiplot layout 1,2 title 'SYNTHETIC placeholder data (not simulation results)' font ',10'
do for [k=1:2] {
  dir = (k == 1 ? 'fig3_S1' : 'fig4_S2'); s = (k == 1 ? 'S1' : 'S2')
  set title sprintf('%s (lab scale), δ = 10 m', s)
  set xlabel 'Distance from the deepest keel point, x - x_D [m]'
  set ylabel 'Elevation, z [m]'
  set xrange [-3:3]; set yrange [-1.4:0.6]
  set key bottom right
  # depth d = -bottom - t_r is plotted as z = -d; the band is ±1 std.
  plot D.dir.'/mean_profile.csv' u 1:(-$2-$3):(-$2+$3) w filledcurves fc rgb '#b9d3ea' fs solid 0.7 noborder title '±1 STD (keel)', \
       '' u 1:($4-$5):($4+$5) w filledcurves fc rgb '#e3e3e3' fs solid 0.7 noborder title '±1 STD (sail)', \
       '' u 1:(-$2) w l ls 5 title 'mean keel', \
       '' u 1:4 w l ls 2 title 'mean sail', \
       0 w l lc rgb '#4a90d9' dt 3 lw 0.8 title 'water line'
}
unset multiplot
