# fig4_index_bows.gp — Figure 4: water's index n(lambda) (Huibers) per band, and the bow
# radii found in each band's table next to Descartes' analytic angles. Data: bands.csv.
load root.'/figures/common.gpi'
f = tables.'/bands.csv'
set multiplot layout 1,2 title 'Dispersion and bow radius per band'
set xlabel 'wavelength (nm)'
set ylabel 'n'
set key top right
plot f skip 1 using 2:5 with linespoints pt 7 ps 0.6 lw 1.5 title 'n({/Symbol l}), Huibers 1997'
set ylabel 'radius from the antisolar point (deg)'
set key center right
plot f skip 1 using 2:6 with points pt 7 ps 0.8 lc rgb '#cc3311' title 'primary, table peak', \
     f skip 1 using 2:8 with lines lc rgb '#cc3311' dt 2 title 'primary, Descartes', \
     f skip 1 using 2:7 with points pt 5 ps 0.8 lc rgb '#229944' title 'secondary, table peak', \
     f skip 1 using 2:9 with lines lc rgb '#229944' dt 2 title 'secondary, Descartes'
unset multiplot
