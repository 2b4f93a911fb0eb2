# Fig. M — the mini ridging ensemble (real runs, beyond the paper's figures): a thickness sweep h = 0.05–0.11 m
# with two repeats each on the reduced S1-type scene of cases/mini (1.5 m × 3 m floe, S1 ice, 0.2 m/s, δ ≤ 1.6 m).
# (a) F–δ of every run (thin; a few contact spikes above 450 N are clipped) and the running means of the set
# means (thick, 0.2 m window); (b) F̄_II/L (δ > 0.8 m) of every run against h with the
# fits of the thickness law; (c) D* = D/h against δ; (d) mean keel profiles at δ = 1.6 m (lines and repeats,
# centred on the deepest point, rigid floe thickness removed).
# Data: data/mini/h<h>/{records,set_mean,keel,mean_profile}.csv and data/mini/thickness/{thickness_points.csv,
# thickness_fit.gp}, written by scripts/mini-ensemble, i.e.
#   ridgedem analyze out/mini/h<h>_s*.h5 --out paper/data/mini/h<h> --phase-window 0.2 --slope-interval 0.4 --phase-start 0.8
#   ridgedem analyze out/mini/*.h5 --thickness-ensemble --phase-start 0.8 --out paper/data/mini/thickness
name = 'figM'; wcm = 17.0; hcm = 12.0
load 'common.gp'
M = 'data/mini/'
hs = '0.05 0.065 0.08 0.095 0.11'
col(i) = word('#1f5fa8 #2ca02c #d98c1f #c0392b #7b3fa0', i)
set multiplot layout 2,2 title 'Mini ensemble (cases/mini): reduced S1-type ridging scene, real runs' font ',10'
set title '(a) ridging force'
set xlabel 'Distance of ice pushed, δ [m]'; set ylabel 'F [N]'
set xrange [0:1.6]; set yrange [0:450]
set key top left font ',8'
plot for [i=1:words(hs)] M.'h'.word(hs,i).'/records.csv' u 1:2 w l lc rgb col(i) lw 0.4 notitle, \
     for [i=1:words(hs)] M.'h'.word(hs,i).'/records.csv' u 1:3 w l lc rgb col(i) lw 0.4 notitle, \
     for [i=1:words(hs)] M.'h'.word(hs,i).'/set_mean.csv' u 1:4 w l lc rgb col(i) lw 2 title 'h = '.word(hs,i).' m'
load M.'thickness/thickness_fit.gp'
set title '(b) thickness law, δ > 0.8 m'
set xlabel 'Ice thickness, h [m]'; set ylabel 'F_{II}/L [N/m]'
set xrange [0:0.12]; set yrange [0:*]
set key top left font ',8'
set label 1 sprintf("origin: r = %.3f\nh^{3/2}: r = %.3f\npower: p = %.2f [%.2f, %.2f]", r_origin, r_32, p_power, p_lo, p_hi) \
    at graph 0.55, graph 0.25 font ',8'
plot a_origin*x w l ls 3 title 'F/L = a h', a_32*x**1.5 w l lc rgb '#7f7f7f' dt 4 lw 1 title 'a h^{3/2}', \
     M.'thickness/thickness_points.csv' u 6:11 w p pt 7 ps 0.7 lc rgb '#1f5fa8' title 'runs'
unset label 1
set title '(c) keel depth'
set xlabel 'δ [m]'; set ylabel 'D* = D/h [-]'
set xrange [0:1.6]; set yrange [*:*]
set key top left font ',8'
plot for [i=1:words(hs)] M.'h'.word(hs,i).'/keel.csv' u 1:6 w lp pt 7 ps 0.4 lc rgb col(i) title 'h = '.word(hs,i).' m'
set title '(d) mean keel profile, δ = 1.6 m'
set xlabel 'x − x_{deepest} [m]'; set ylabel 'keel depth z_w − bottom − t_r [m]'
set xrange [-1.5:1.0]; set yrange [*:*] reverse
plot for [i=1:words(hs)] M.'h'.word(hs,i).'/mean_profile.csv' u 1:2 w l lc rgb col(i) lw 1.5 title 'h = '.word(hs,i).' m'
unset multiplot
