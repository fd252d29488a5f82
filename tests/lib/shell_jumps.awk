# stdin: oiiotool --dumpdata of rain.exr (21 bands); -v W H F (fov, deg) B1 B2 (comma lists
# of each band's bows, deg). Along the middle row's right half, from the antisolar point at
# the image's centre: the largest pixel-to-pixel jump of each band's light inside min(B1) -
# 3 deg (the shell's inner edge) and outside max(B2) + 3 (its outer edge), over that band's
# largest within 1.5 deg of its primary. Prints the worst ratio inside, its band, outside, its band.
BEGIN { nb = split(B1, b1, ","); split(B2, b2, ","); t = sin(F / 360 * 3.14159265) / cos(F / 360 * 3.14159265)
  lo = 180; hi = 0; for (k = 1; k <= nb; k++) { if (b1[k] < lo) lo = b1[k]; if (b2[k] > hi) hi = b2[k] } }
/^ *Pixel/ { gsub(/[(),:]/, " "); x = $2; y = $3
  if (y != int(H / 2) || x < W / 2) next
  u = (2 * (x + 0.5) / W - 1) * t; vv = (2 * (y + 0.5) / H - 1) * t * H / W
  a = atan2(sqrt(u * u + vv * vv), 1) * 180 / 3.14159265
  for (k = 1; k <= nb; k++) {
    v = $(3 + k)
    if (x > W / 2) { m = (a + pa) / 2; d = v - pv[k]; if (d < 0) d = -d
      r = m < lo - 3 ? "in" : m > hi + 3 ? "out" : (m > b1[k] - 1.5 && m < b1[k] + 1.5) ? "p" : ""
      if (r != "" && d > J[r, k]) J[r, k] = d }
    pv[k] = v }
  pa = a }
END { wi = -1; wo = -1
  for (k = 1; k <= nb; k++) { if (!(J["p", k] > 0)) { print "no primary in band " k - 1; exit 1 }
    ri = J["in", k] / J["p", k]; ro = J["out", k] / J["p", k]
    if (ri > wi) { wi = ri; ki = k } if (ro > wo) { wo = ro; ko = k } }
  printf "%.4f %d %.4f %d\n", wi, ki - 1, wo, ko - 1 }
