# fig1_one_ray.gp — Figure 1: one ray through a drop (Descartes' primary ray of the middle
# band): entry refraction, one internal reflection, exit; incidence i, refraction r and
# deviation D marked. Data: tablegen --ray-paths (ray_angles.csv).
load root.'/figures/common.gpi'
f = data.'/ray_angles.csv'
stats f skip 1 using 2 nooutput; n = STATS_max
stats f skip 1 using 4 nooutput; inc = STATS_max
stats f skip 1 using 5 nooutput; ref = STATS_max
stats f skip 1 using 6 nooutput; dev = STATS_max
stats f skip 1 using 1 nooutput; lam = STATS_max
array X[5]; array Y[5]
do for [q = 0:4] {
    stats f skip 1 using (column(8 + 2 * q)) nooutput; X[q + 1] = STATS_max
    stats f skip 1 using (column(9 + 2 * q)) nooutput; Y[q + 1] = STATS_max
}
set size ratio -1
set xrange [-1.8:1.8]; set yrange [-2.2:1.5]
unset grid; unset xtics; unset ytics; unset border
set title sprintf('One ray in a drop: {/Symbol l} = %g nm, n = %.4f (Descartes primary ray)', lam, n)
set object 1 circle at 0,0 size 1 fc rgb '#d8ecff' fs solid 0.6 border lc rgb '#4477aa' lw 1.5
do for [q = 1:4] { set arrow q from X[q], Y[q] to X[q + 1], Y[q + 1] head filled size 0.06,20 lw 2.2 lc rgb '#cc3311' }
# normals at entry and exit (dashed, through the centre)
set arrow 10 from 0,0 to 1.45 * X[2], 1.45 * Y[2] nohead dt 2 lc rgb '#555555'
set arrow 11 from 0,0 to 1.45 * X[4], 1.45 * Y[4] nohead dt 2 lc rgb '#555555'
set arrow 12 from X[2], Y[2] to X[2] + 0.9, Y[2] nohead dt 3 lc rgb '#999999'
set label 1 sprintf('i = %.2f°', inc) at X[2] - 0.55, Y[2] + 0.22
set label 2 sprintf('r = %.2f°', ref) at X[2] + 0.12, Y[2] - 0.2
set label 3 'internal reflection' at X[3] + 0.05, Y[3] - 0.12
set label 4 sprintf('D = %.2f° deviation (bow at %.2f°)', dev, 180 - dev) at -1.75, -2.05
set label 5 'sunlight' at -1.75, Y[1] + 0.1
plot NaN notitle
