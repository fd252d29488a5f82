# fig5_band_weights.gp — Figure 5: the band weights the compositor uses, CIE 1931 CMFs x
# D65 integrated over each band (white reflector Y = 1). Data: compositor --weights.
load root.'/figures/common.gpi'
f = data.'/weights.csv'
set title 'Compositor band weights: {/Symbol \362} CMF {/Symbol \264} D65 over each band'
set xlabel 'wavelength (nm)'
set ylabel 'weight per unit band radiance'
set style fill transparent solid 0.35 border
set key top right
plot f skip 1 using 2:5:($4 - $3) with boxes lc rgb '#dd3311' title 'X', \
     f skip 1 using 2:6:($4 - $3) with boxes lc rgb '#229944' title 'Y', \
     f skip 1 using 2:7:($4 - $3) with boxes lc rgb '#3355cc' title 'Z'
