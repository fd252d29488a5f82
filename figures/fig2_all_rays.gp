# fig2_all_rays.gp — Figure 2: rays leaving the drop for light from the left, coloured by
# order; they crowd (caustics) along the primary and secondary bow directions.
# Data: tablegen --ray-paths (ray_paths.csv → rays.dat), bows from bands.csv (marks.csv).
load root.'/figures/common.gpi'
stats data.'/marks.csv' skip 1 using 2 nooutput; bow1 = STATS_max
stats data.'/marks.csv' skip 1 using 3 nooutput; bow2 = STATS_max
set size ratio -1
set xrange [-4:3]; set yrange [-3.2:3.2]
unset xtics; unset ytics; unset border; unset grid
set title 'Rays leaving a drop, light from the left, by order'
set object 1 circle at 0,0 size 1 fc rgb '#d8ecff' fs solid 0.5 border lc rgb '#4477aa'
set linetype 1 lc rgb '#aaaaaa' lw 0.6
set linetype 2 lc rgb '#66aadd' lw 0.6
set linetype 3 lc rgb '#dd3311' lw 0.8
set linetype 4 lc rgb '#229944' lw 0.8
set linetype 5 lc rgb '#8855bb' lw 0.6
set linetype 6 lc rgb '#ddaa00' lw 0.6
a1 = -(180 - bow1) * pi / 180; a2 = (180 - bow2) * pi / 180
set arrow 1 from 0,0 to 3.9 * cos(a1), 3.9 * sin(a1) nohead dt 2 lw 1.5 lc rgb '#000000'
set arrow 2 from 0,0 to 3.9 * cos(a2), 3.9 * sin(a2) nohead dt 2 lw 1.5 lc rgb '#000000'
set label 1 sprintf('primary bow: %.2f° from the antisolar point', bow1) at 3.0 * cos(a1) + 0.2, 3.0 * sin(a1) left
set label 2 sprintf('secondary bow: %.2f°', bow2) at 3.0 * cos(a2) + 0.2, 3.0 * sin(a2) left
set datafile separator whitespace
set key bottom right
plot data.'/rays.dat' using 1:2:3 with lines lc variable notitle, NaN with lines lt 6 title 'sunlight', \
     NaN with lines lt 1 title 'external reflection', NaN with lines lt 2 title 'k = 0 (through)', \
     NaN with lines lt 3 title 'k = 1 (primary)', NaN with lines lt 4 title 'k = 2 (secondary)', \
     NaN with lines lt 5 title 'k = 3'
