/* water.h — refractive index of liquid water in the visible (Huibers 1997). */
#ifndef IRIS_WATER_H
#define IRIS_WATER_H

/* Real index of water at wavelength lambda_nm (nm), Huibers, Appl. Opt. 36(16) 3785 (1997).
 * Valid roughly 400–700 nm; used unchanged outside with the caller's consent. */
double water_index(double lambda_nm);

#endif
