/* sunlight.h — the direct sun's spectrum at the ground, for a sun at a given elevation.
 *
 * The extraterrestrial spectrum E0(λ) (ASTM G-173's, at the mean Earth–Sun distance)
 * times the atmosphere's transmittance along the sun's path, as Bird & Riordan's SPECTRL2
 * model has it (Bird & Riordan 1986, J. Climate Appl. Meteor. 25, 87–97; SERI/TR-215-2436):
 *   T = T_rayleigh · T_aerosol · T_ozone · T_water · T_mixed · T_O4
 *   T_rayleigh = exp(−M' / (λ⁴ (115.6406 − 1.3366 / λ²)))       λ in µm, M' = M · P / P0
 *   T_aerosol  = exp(−β λ^−α M)                                 Ångström's law
 *   T_ozone    = exp(−k_o(λ) O3 M_o),  M_o = (1 + h/R) / √(sin² e + 2 h/R), h = 22 km
 *   T_water    = exp(−0.2385 a_w W M / (1 + 20.07 a_w W M)^0.45)
 *   T_mixed    = exp(−1.41 a_u M' / (1 + 118.3 a_u M')^0.45)    O2, CO2 bands
 *   T_O4       = exp(−σ_O4(λ) C M),  C = ∫ n_O2² dz above the observer (sunlight_o2_pair_column)
 * with the relative air mass M of Kasten & Young 1989 (Applied Optics 28, 4735), which
 * holds down to the horizon, and the pressure P of the US Standard Atmosphere 1976 at the
 * observer's altitude. The ozone's absorption k_o is Bogumil et al.'s (2003) laboratory
 * cross-section at 243 K (the ozone layer's temperature), averaged over each nanometre:
 * SPECTRL2's 10 nm coefficients put the Chappuis band's peak 13 % low, which matters most
 * at sunset (the ozone then lies along 12 air masses). Water's and the mixed gases'
 * coefficients are SPECTRL2's, each the mean over its wavelength's interval (halfway to
 * its neighbours in the table), as its ~10 nm tables mean them. SPECTRL2 has no O2–O2
 * (O4) collision-induced absorption, whose bands at 477, 532, 577 and 630 nm ASTM G-173's
 * SMARTS has: σ_O4 is Thalman & Volkamer's (2013, Phys. Chem. Chem. Phys. 15, 15371)
 * cross-section, cm⁵ per molecule², at 293 K (336–601 nm) and its 630 nm band at 287 K
 * (601–654 nm, as HITRAN's collision-induced section has it, Karman et al. 2019), averaged
 * over each nanometre; the pair column C is the US Standard Atmosphere's, 1.32e43
 * molecules² cm⁻⁵ at sea level; its air mass is M. The O2 γ band (628 nm) and water's
 * weak lines between SPECTRL2's nodes (590, 622–632, 650 nm) are left out. The data
 * files are in data/ (data/README.md names their sources). No refraction: e is the sun's
 * elevation as the scene gives it. Diffuse sky light is not part of this: it is the
 * direct beam. */
#ifndef IRIS_SUNLIGHT_H
#define IRIS_SUNLIGHT_H

#include <stddef.h>
#include <stdio.h>

#include "bands.h"
#include "cie.h"

typedef struct {
    double turbidity;   /* Ångström's β: the aerosol's optical depth at 1 µm */
    double angstrom;    /* Ångström's α: τ_a(λ) = β (λ / 1 µm)^−α */
    double ozone_cm;    /* the ozone column, atm-cm (0.34 = 340 Dobson units) */
    double water_cm;    /* precipitable water, cm */
    double altitude_km; /* the observer's height above sea level, km */
} SunAtmosphere;

/* The tables of data/ on one 1 nm grid from SUNLIGHT_LO_NM to SUNLIGHT_HI_NM. */
#define SUNLIGHT_LO_NM 300
#define SUNLIGHT_HI_NM 1070
#define SUNLIGHT_N (SUNLIGHT_HI_NM - SUNLIGHT_LO_NM + 1)
typedef struct {
    double etr[SUNLIGHT_N];    /* ASTM G-173's extraterrestrial spectrum, W m⁻² nm⁻¹ */
    double ozone[SUNLIGHT_N];  /* ozone's absorption, per atm-cm */
    double water[SUNLIGHT_N];  /* SPECTRL2's water-vapour coefficient, per cm */
    double mixed[SUNLIGHT_N];  /* SPECTRL2's mixed-gas coefficient */
    double o4[SUNLIGHT_N];     /* O2–O2's collision-induced cross-section, cm⁵ per molecule² */
} SunData;

/* The ranges sunlight_check accepts. */
#define SUNLIGHT_MAX_TURBIDITY 2.0
#define SUNLIGHT_MAX_ANGSTROM 4.0
#define SUNLIGHT_MAX_OZONE_CM 1.0
#define SUNLIGHT_MAX_WATER_CM 10.0
#define SUNLIGHT_MAX_ALTITUDE_KM 11.0 /* the standard atmosphere's troposphere */

/* ASTM G-173's atmosphere: rural aerosol of optical depth 0.084 at 500 nm with Ångström's
 * α = 1.14 (Bird & Riordan's rural value; β = 0.084 · 0.5^1.14), ozone 0.3438 atm-cm,
 * water 1.4164 cm, sea level. */
void sunlight_defaults(SunAtmosphere *a);
/* 0, or -1 with "NAME V is not ... (give ...)" in err. */
int sunlight_check(const SunAtmosphere *a, char *err, size_t errlen);

/* Reads data_dir's astm_g173.csv, spectrl2_coefficients.csv, o3_bogumil2003_243k.csv,
 * o4_thalman2013_293k.csv and o4_thalman2013_287k_630nm.csv. 0, or -1 with a one-line
 * reason. */
int sunlight_load(SunData *d, const char *data_dir, char *err, size_t errlen);

/* Kasten & Young's relative air mass for a sun e deg high (e > −6.07995; below the
 * horizon the direct sun is gone anyway). */
double sunlight_air_mass(double elevation_deg);
/* P / P0 at altitude_km in the US Standard Atmosphere 1976. */
double sunlight_pressure_ratio(double altitude_km);
/* The O2 pair column above altitude_km, ∫ n_O2² dz in molecules² cm⁻⁵, in the same
 * atmosphere: n = n0 (T / T0)^(k − 1) in the troposphere (T = T0 − Γ z, k = g M / (R Γ) =
 * 5.255877, n0 = P0 / (k_B T0)), so ∫ from h to 11 km is n(h)² T(h) / (Γ (2k − 1))
 * (1 − (T11 / T(h))^(2k − 1)); above, isothermal at T11 = 216.65 K, n(11 km)² H / 2 with
 * H = R T11 / (M g) = 6.34 km; n_O2 = 0.2095 n. 1.32e43 at sea level. */
double sunlight_o2_pair_column(double altitude_km);

/* The direct normal irradiance E0 · T, W m⁻² nm⁻¹, at grid wavelength lambda_nm. */
double sunlight_direct(const SunData *d, const SunAtmosphere *a, double elevation_deg, int lambda_nm);

/* The direct sun's spectrum as a 1 nm table over the grid (for cie_band_weights). At or
 * below the horizon it is the spectrum at the horizon, so that its shape stays a light's;
 * *luminance (may be NULL) gets its luminance over the bands relative to E0's (0 below the
 * horizon): what a strength of 1 makes of it. Returns 0, or -1 when out of memory or
 * the CMF table does not cover the bands. */
int sunlight_table(const SunData *d, const SunAtmosphere *a, double elevation_deg, const CieTable *cmf,
                   const BandSet *bands, CieTable *out, double *luminance);

/* The CIE XYZ of the direct sun at elevation_deg over the bands, as the compositor sums a
 * light (cie_band_xyz per band), relative to E0's: Y is 1 above the atmosphere, 0 below
 * the horizon. 0, or -1 when the CMF table does not cover the bands. */
int sunlight_xyz(const SunData *d, const SunAtmosphere *a, double elevation_deg, const CieTable *cmf,
                 const BandSet *bands, double xyz[3]);

/* The atmosphere as tablegen writes it into a table set (atmosphere.csv): a header and
 * one row. sunlight_read reads it back (0, or -1 with "atmosphere.csv: ..."). */
void sunlight_write(FILE *f, const SunAtmosphere *a);
int sunlight_read(const char *path, SunAtmosphere *a, char *err, size_t errlen);

#endif
