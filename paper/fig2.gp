# Fig. 2 — top (a) and side (b) views of a ridge at two δ from a real run: deformable ice grey, fixed floes
# (rigid floe with its 30° undercut edge, side floes) blue, arrows for the ice motion.
# Data: data/mini/fig2/{top,side}{,_fixed}_d{0.8,1.6}.dat — the face polygons of two snapshots of the mini
# ensemble run h = 0.095 m, seed 1 (cases/mini, S1 ice), exported by scripts/mini-ensemble with
#   ridgedem export out/mini/h0.095_s1.h5 --out DIR --snapshot 8    (δ = 0.8 m; 16 for δ = 1.6 m)
# (coordinates rounded to 0.1 mm). The paper's Fig. 2 shows a full-scale S1 run at δ = 20 and 60 m; that run is
# beyond this machine (see paper/README.md), so this figure shows the reduced lab-scale scene.
name = 'fig2'; wcm = 17.0; hcm = 10.0
load 'common.gp'
set datafile separator whitespace
unset grid; unset key
ice = '#c8c8c8'; rigid = '#9ecae1'
M = 'data/mini/fig2/'
set multiplot layout 2,2 title 'Mini ensemble run (cases/mini): h = 0.095 m, S1 ice, ridge length L = 1.5 m' font ',10'
do for [d in '0.8 1.6'] {
  set title sprintf('(a) top view, δ = %s m', d)
  set xlabel 'x [m]'; set ylabel 'y [m]'
  set xrange [1.0:6.0]; set yrange [-0.4:1.9]
  set size ratio -1
  set arrow 1 from 1.3, 0.75 to 1.9, 0.75 head filled size screen 0.012,25 lw 2 lc rgb 'black' front
  plot M.'top_fixed_d'.d.'.dat' u 1:2 w filledcurves closed fc rgb rigid notitle, \
       M.'top_d'.d.'.dat' u 1:2 w filledcurves closed fc rgb ice notitle, \
       '' u 1:2 w l lc rgb '#606060' lw 0.2 notitle, \
       M.'top_fixed_d'.d.'.dat' u 1:2 w l lc rgb '#3a78b5' lw 0.6 notitle
  unset arrow 1
}
do for [d in '0.8 1.6'] {
  set title sprintf('(b) side view, δ = %s m', d)
  set xlabel 'x [m]'; set ylabel 'z [m]'
  set xrange [1.0:6.0]; set yrange [-0.8:0.3]
  set size noratio
  set arrow 1 from 1.3, 0.18 to 1.9, 0.18 head filled size screen 0.012,25 lw 2 lc rgb 'black' front
  set arrow 2 from graph 0, first 0 to graph 1, first 0 nohead lc rgb '#4a90d9' lw 0.6 dt 3 back
  plot M.'side_fixed_d'.d.'.dat' u 1:2 w filledcurves closed fc rgb rigid notitle, \
       M.'side_d'.d.'.dat' u 1:2 w filledcurves closed fc rgb ice notitle, \
       '' u 1:2 w l lc rgb '#606060' lw 0.2 notitle, \
       M.'side_fixed_d'.d.'.dat' u 1:2 w l lc rgb '#3a78b5' lw 0.6 notitle
  unset arrow 1; unset arrow 2
}
unset multiplot
