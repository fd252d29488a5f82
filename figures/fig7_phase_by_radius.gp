# fig7_phase_by_radius.gp — Figure 7: the droplet phase function at 550 nm by drop radius,
# Lorenz-Mie theory (gamma distributions, effective variance 0.002) against geometric
# optics, as Qsca p, so that Mie's diffraction half (Qsca = 2) does not halve its bows: the forward diffraction peak over the whole sphere, and the bows. Small drops
# move the primary inwards and widen it into a fogbow; drops of 0.1-0.5 mm stack
# supernumeraries inside it.
# Data: tablegen --model mie --band 550 per radius (mie-R.dat), tablegen --band 550 (geometric.dat).
load root.'/figures/common.gpi'
set datafile separator whitespace
set multiplot layout 1,2 title 'Droplet phase function at 550 nm by drop radius (Lorenz-Mie; geometric optics in grey)'
set logscale y
set format y '10^{%L}'
set key top right
set xlabel 'scattering angle {/Symbol q} (deg)'
set ylabel 'Q_{sca} p  (1/sr, per geometric cross-section)'
set xrange [0:180]
set yrange [1e-3:1e6]
plot data.'/geometric.dat' using 1:4 with lines lw 2 lc rgb '#999999' title 'geometric', \
     data.'/mie-10.dat' using 1:4 with lines lc rgb '#1b9e77' title '10 µm', \
     data.'/mie-100.dat' using 1:4 with lines lc rgb '#d95f02' title '0.1 mm', \
     data.'/mie-500.dat' using 1:4 with lines lc rgb '#7570b3' title '0.5 mm'
unset logscale y
set format y '%g'
set xlabel 'angle from the antisolar point (deg)'
set xrange [30:58]
set yrange [0:0.25]
set key top left
set label 1 'geometric primary: 0.7 (off scale)' at graph 0.97, graph 0.42 right
plot data.'/geometric.dat' using 2:4 with lines lw 2 lc rgb '#999999' title 'geometric', \
     data.'/mie-10.dat' using 2:4 with lines lc rgb '#1b9e77' title '10 µm', \
     data.'/mie-20.dat' using 2:4 with lines lc rgb '#66a61e' title '20 µm (fogbow)', \
     data.'/mie-100.dat' using 2:4 with lines lc rgb '#d95f02' title '0.1 mm', \
     data.'/mie-250.dat' using 2:4 with lines lc rgb '#e7298a' title '0.25 mm', \
     data.'/mie-500.dat' using 2:4 with lines lc rgb '#7570b3' title '0.5 mm'
unset multiplot
