/* orders.h — each scattering order's polarization, for figures (tablegen
 * --order-polarization): the ray tracer's own per-column s and p energies, which
 * droplet.csv sums over the columns (phase_s, phase_p) or over s and p (ext, k0..., tail).
 *
 * droplet_orders.csv  every band, one row per bin in increasing cos θ (as droplet.csv):
 *     lambda_nm,theta_lo_deg,theta_hi_deg, then each column's phase (1/sr) for s- and
 *     p-polarized sunlight: ext_s,ext_p,k0_s,k0_p,...,tail_s,tail_p. The mean of a
 *     column's s and p is droplet.csv's column; the sum of the _s columns is its phase_s.
 * descartes.csv  every band and order k = 1..max_k: Descartes' bow radius (deg from the
 *     antisolar point), the Fresnel factors (1 − R)² R^k of s and p at its ray (airy.h) and
 *     their degree of polarization (s − p) / (s + p):
 *     lambda_nm,n,k,bow_deg,t_s,t_p,dop. */
#ifndef IRIS_ORDERS_H
#define IRIS_ORDERS_H

#include <stdio.h>

#include "../common/bands.h"
#include "buckets.h"
#include "droplet.h"

/* tables[bands->count], traced geometric tables (max_k >= 0). */
void orders_write_csv(FILE *f, const BandSet *bands, const BucketLayout *b, const DropletTable *tables);
void orders_write_descartes(FILE *f, const BandSet *bands, const DropletTable *tables);

#endif
