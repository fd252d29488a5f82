# fig3_phase.gp — Figure 3: the droplet phase function per band (each curve in its band's
# own colour), against cos theta on a log scale, and against the angle from the antisolar
# point zoomed on 38-56 deg; bows and Alexander's dark band marked for the middle band.
# Data: droplet.csv (phase.dat), bands.csv (marks.csv), compositor --weights (colours).
load root.'/figures/common.gpi'
stats data.'/marks.csv' skip 1 using 2 nooutput; bow1 = STATS_max
stats data.'/marks.csv' skip 1 using 3 nooutput; bow2 = STATS_max
stats data.'/marks.csv' skip 1 using 1 nooutput; lam = STATS_max
set datafile separator whitespace
stats data.'/phase.dat' using 2 nooutput; nb = STATS_blocks
set multiplot layout 1,2 title sprintf('Droplet phase function, %d bands (geometric optics)', nb)
set logscale y
set format y '10^{%L}'
set xlabel 'cos {/Symbol q}  ({/Symbol q} = scattering angle)'
set ylabel 'phase function p  (1/sr)'
set xrange [-1:1]
c1 = -cos(bow1 * pi / 180); c2 = -cos(bow2 * pi / 180)
set object 1 rect from c2, graph 0 to c1, graph 1 fc rgb '#cccccc' fs solid 0.4 noborder behind
set arrow 1 from c1, graph 0 to c1, graph 1 nohead dt 2
set arrow 2 from c2, graph 0 to c2, graph 1 nohead dt 2
set label 1 'dark band' at c2, graph 0.93 right offset -0.3,0
plot for [k = 0:nb - 1] data.'/phase.dat' index k using 2:4:5 with lines lc rgb variable notitle
unset object 1; unset arrow 1; unset arrow 2; unset label 1
set xlabel 'angle from the antisolar point (deg)'
set xrange [38:56]
set object 2 rect from bow1, graph 0 to bow2, graph 1 fc rgb '#cccccc' fs solid 0.4 noborder behind
set arrow 3 from bow1, graph 0 to bow1, graph 1 nohead dt 2
set arrow 4 from bow2, graph 0 to bow2, graph 1 nohead dt 2
set label 2 sprintf('%.2f°', bow1) at bow1, graph 0.96 right offset -0.3,0
set label 3 sprintf('%.2f°', bow2) at bow2, graph 0.96 left offset 0.3,0
set label 4 sprintf("Alexander's dark band\n(marks: %g nm bows)", lam) at 0.5 * (bow1 + bow2), graph 0.55 center
plot for [k = 0:nb - 1] data.'/phase.dat' index k using 3:4:5 with lines lc rgb variable notitle
unset multiplot
