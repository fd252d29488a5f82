/* probe.h — the light probe (--light-probe, --light-base): how much of the sunlight the
 * rain in view gets against what it would get unshadowed, said when far less; with the
 * grey pass, the azimuth round the antisolar point (bowview.h: where the bows fall); with
 * the tint probe (--light-tint), how the scene colours the rain's light (tint.h). */
#ifndef IRIS_PROBE_H
#define IRIS_PROBE_H

#include "bowview.h"
#include "cli.h"
#include "tint.h"

/* Reads the probes, says what they show; the azimuth into *az (with --grey; free its
 * psi_deg and unknown), the tint into *tint (tint_free). Nothing is measured with a mesh
 * camera (--mesh-camera): it says why. Returns 0 or an exit status (status.h), said. */
int probe_report(const CompositorOptions *o, BowAzimuth *az, Tint *tint);

#endif
