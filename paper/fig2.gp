# Fig. 2 — top (a) and side (b) views of a full-scale ridge at two δ: deformable ice grey, rigid floe blue,
# arrows for the ice motion. Data: SYNTHETIC schematic polygons data/synthetic/fig2/{top,side}_d{20,60}.dat
# (index 0 rigid floe, index 1 deformable ice), written by ridgedem analyze --synthetic paper --out paper/data/synthetic
# With real runs: polygons from a result's /snapshots and /shapes (a snapshot exporter is still to be written).
name = 'fig2'; wcm = 17.0; hcm = 11.0
load 'common.gp'
set datafile separator whitespace
unset grid; unset key
ice = '#c8c8c8'; rigid = '#9ecae1'
set multiplot layout 2,2 title 'SYNTHETIC schematic (not a simulation): h = 0.95 m, L = 60 m' font ',10'
do for [d in '20 60'] {
  set title sprintf('(a) top view, δ = %s m', d)
  set xlabel 'x [m]'; set ylabel 'y [m]'
  set xrange [-45:25]; set yrange [-2:62]
  set size ratio -1
  set arrow 1 from -40, 30 to -30, 30 head filled size screen 0.012,25 lw 2 lc rgb 'black' front
  plot D.'fig2/top_d'.d.'.dat' index 0 u 1:2 w filledcurves closed fc rgb rigid notitle, \
       '' index 1 u 1:2 w filledcurves closed fc rgb ice notitle, \
       '' index 1 u 1:2 w l lc rgb '#606060' lw 0.3 notitle, \
       '' index 0 u 1:2 w l lc rgb '#3a78b5' lw 0.6 notitle
  unset arrow 1
}
do for [d in '20 60'] {
  set title sprintf('(b) side view, δ = %s m', d)
  set xlabel 'x [m]'; set ylabel 'z [m]'
  set xrange [-45:25]; set yrange [-8:3]
  set size noratio
  set arrow 1 from -40, 1.8 to -30, 1.8 head filled size screen 0.012,25 lw 2 lc rgb 'black' front
  set arrow 2 from graph 0, first 0 to graph 1, first 0 nohead lc rgb '#4a90d9' lw 0.6 dt 3 back
  plot D.'fig2/side_d'.d.'.dat' index 0 u 1:2 w filledcurves closed fc rgb rigid notitle, \
       '' index 1 u 1:2 w filledcurves closed fc rgb ice notitle, \
       '' index 1 u 1:2 w l lc rgb '#606060' lw 0.3 notitle, \
       '' index 0 u 1:2 w l lc rgb '#3a78b5' lw 0.6 notitle
  unset arrow 1; unset arrow 2
}
unset multiplot
