# fig6_chromaticity.gp — Figure 6: colours along a radial cut through the rendered default
# bow (lit side, azimuth -30 deg), on the CIE 1931 xy diagram with the sRGB gamut.
# Data: render + compositor --xyz + radialcut (cut.csv), CIE CMFs (locus), --gamut.
load root.'/figures/common.gpi'
set size ratio -1
set xrange [0:0.8]; set yrange [0:0.9]
set xlabel 'x'; set ylabel 'y'
set title 'Colours along a radial cut through the rendered bow (CIE 1931 xy)'
set cblabel 'angle from the antisolar point (deg)'
set palette defined (0 '#222266', 1 '#2266cc', 2 '#22aa66', 3 '#dddd22', 4 '#dd5511', 5 '#881111')
set key bottom right
stats data.'/gamut.csv' skip 1 every ::4::4 using 2 nooutput; wx = STATS_max
stats data.'/gamut.csv' skip 1 every ::4::4 using 3 nooutput; wy = STATS_max
set label 1 'D65' at wx + 0.01, wy + 0.01
plot data.'/locus.dat' using 1:2 with lines lw 1.5 lc rgb '#444444' title 'spectral locus', \
     data.'/gamut.csv' skip 1 every ::0::3 using 2:3 with lines lw 1.5 lc rgb '#000000' title 'sRGB gamut', \
     data.'/cut.csv' skip 1 using 2:3:1 with linespoints pt 7 ps 0.7 lw 0.5 lc palette title 'bow, 30-60 deg', \
     '+' using (wx):(wy) every ::0::0 with points pt 2 ps 1.5 lc rgb '#000000' notitle
