# fig9_polarization.gp — Figure 9: the degree of polarization (s - p) / (s + p) of the light a
# drop scatters at 550 nm, against the angle from the antisolar point (s: the field along
# the bow, perpendicular to the scattering plane). Top: geometric optics, orders 1-3, each
# order's own s and p (tablegen --order-polarization), Fresnel's value at each Descartes
# ray marked; the bows leave near Brewster's angle inside the drop, so they are strongly
# s-polarized. Bottom: the whole phase function near the bows, geometric optics against
# Lorenz-Mie for 0.25 mm drops (figure 7's gamma distribution; s and p averaged over
# 0.14 deg against the distribution's fine ripple), whose supernumeraries are polarized by
# turns: the p fringes fall in s's gaps. An order's curve runs wherever it sends light,
# however faint (the tertiary's dark side, left of its bow, holds a 1e-3 of its bow's).
# Data: dop-k1..3.dat, dop-descartes.dat (k, bow_deg, dop), dop-geometric.dat, dop-mie-250.dat.
load root.'/figures/common.gpi'
set datafile separator whitespace
set multiplot layout 2,1 title 'Degree of polarization (s - p)/(s + p) at 550 nm'
set xlabel 'angle from the antisolar point (deg)'
set ylabel 'degree of polarization'
set xrange [0:180]
set yrange [-0.55:1.15]
set xtics 20
set key bottom center horizontal maxrows 2
plot data.'/dop-k1.dat' using 1:2 with lines lw 2 lc rgb '#1b9e77' title 'primary (k = 1)', \
     data.'/dop-k2.dat' using 1:2 with lines lw 2 lc rgb '#d95f02' title 'secondary (k = 2)', \
     data.'/dop-k3.dat' using 1:2 with lines lw 2 lc rgb '#7570b3' title 'tertiary (k = 3)', \
     data.'/dop-descartes.dat' using 2:3 with points pt 7 ps 1.2 lc rgb '#000000' title 'Fresnel at the Descartes rays', \
     data.'/dop-descartes.dat' using 2:3:(sprintf('%.2f', $3)) with labels offset 0,1 notitle
set xrange [34:56]
set xtics 2
set yrange [-0.9:1.05]
set key bottom center horizontal maxrows 2
plot data.'/dop-geometric.dat' using 1:2 with lines lw 2 lc rgb '#999999' title 'geometric, all orders', \
     data.'/dop-mie-250.dat' using 1:2 with lines lc rgb '#e7298a' title 'Mie, 0.25 mm (over 0.14 deg)', \
     data.'/dop-descartes.dat' using 2:($1 <= 2 ? $3 : NaN) with points pt 7 ps 1.2 lc rgb '#000000' title 'Fresnel at the Descartes rays'
unset multiplot
