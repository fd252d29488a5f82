# fig8_airy_mie.gp — Figure 8: Airy's theory of the rainbow (tablegen --model airy) beside
# Lorenz-Mie theory at 550 nm, for 0.5 mm and 0.1 mm drops (gamma, effective variance
# 0.002): at 0.5 mm they agree on the bow and its supernumeraries; at 0.1 mm Airy's bow
# is 0.15 deg too far in and the supernumeraries drift, the edge of its validity.
# Data: tablegen --band 550 --model airy|mie per radius (airy-R.dat, mie-R.dat).
load root.'/figures/common.gpi'
set datafile separator whitespace
set multiplot layout 2,1 title "Airy's theory against Lorenz-Mie, 550 nm"
set xlabel 'angle from the antisolar point (deg)'
set ylabel 'p  (1/sr)'
set xrange [34:56]
set yrange [0:*]
set key top left
plot data.'/mie-500.dat' using 2:3 with lines lw 2 lc rgb '#7570b3' title 'Mie, 0.5 mm', \
     data.'/airy-500.dat' using 2:3 with lines dt 2 lw 1.5 lc rgb '#000000' title 'Airy, 0.5 mm'
plot data.'/mie-100.dat' using 2:3 with lines lw 2 lc rgb '#d95f02' title 'Mie, 0.1 mm', \
     data.'/airy-100.dat' using 2:3 with lines dt 2 lw 1.5 lc rgb '#000000' title 'Airy, 0.1 mm'
unset multiplot
