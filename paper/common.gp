# paper/common.gp — shared look of the figures (loaded by every fig*.gp after it sets `name`, `wcm`, `hcm`).
# Called by scripts/figures as: gnuplot -e "fmt='png'" figN.gp  (and fmt='pdf'); run from paper/.
if (!exists("fmt")) fmt = 'png'
if (!exists("outdir")) outdir = 'figures'
if (!exists("wcm")) wcm = 17.0
if (!exists("hcm")) hcm = 8.0
if (fmt eq 'pdf') {
  set terminal pdfcairo enhanced color font 'Helvetica,9' size wcm cm, hcm cm linewidth 1.2
} else {
  set terminal pngcairo enhanced color font 'Helvetica,10' size int(wcm*60), int(hcm*60) linewidth 1.3
}
set output sprintf('%s/%s.%s', outdir, name, fmt)
set datafile separator ','
set datafile commentschars '#'
set border lw 1
set tics out nomirror
set key opaque box lc rgb '#bbbbbb' samplen 2.5 spacing 1.1 Left reverse
set grid lc rgb '#dddddd' lw 0.6
if (!exists("D")) D = 'data/synthetic/'   # scripts/figures --data-dir DIR sets D = 'DIR/'
# Repeats: thin grey-blue lines; means: black; phase line: dashed.
set style line 1 lc rgb '#7f9fbf' lw 0.8
set style line 2 lc rgb '#000000' lw 2.0
set style line 3 lc rgb '#c0392b' lw 1.2 dt 2
set style line 4 lc rgb '#d98c1f' lw 0.8
set style line 5 lc rgb '#1f5fa8' lw 2.0
set style line 6 lc rgb '#7f7f7f' lw 1.0
