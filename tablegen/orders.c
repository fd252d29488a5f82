/* orders.c — droplet_orders.csv and descartes.csv: each order's s and p, for figures. */
#include "orders.h"

#include "airy.h"

/* A column's name as droplet.csv's header gives it: ext, k0..k<max_k>, tail. */
static void column_name(char *buf, size_t len, const DropletTable *t, int col)
{
    if (col == DROPLET_COL_EXT)
        snprintf(buf, len, "ext");
    else if (col == t->ncols - 1)
        snprintf(buf, len, "tail");
    else
        snprintf(buf, len, "k%d", col - DROPLET_COL_K(0));
}

void orders_write_csv(FILE *f, const BandSet *bands, const BucketLayout *b, const DropletTable *tables)
{
    fputs("lambda_nm,theta_lo_deg,theta_hi_deg", f);
    for (int col = 0; col < tables[0].ncols; col++) {
        char name[16];
        column_name(name, sizeof name, &tables[0], col);
        fprintf(f, ",%s_s,%s_p", name, name);
    }
    fputc('\n', f);
    for (int band = 0; band < bands->count; band++) {
        const DropletTable *t = &tables[band];
        for (int bin = b->nbins - 1; bin >= 0; bin--) {
            fprintf(f, "%.10g,%.10g,%.10g", t->lambda_nm, buckets_theta_lo_deg(b, bin), buckets_theta_hi_deg(b, bin));
            for (int col = 0; col < t->ncols; col++)
                fprintf(f, ",%.10e,%.10e", droplet_phase(t, b, col, bin, 0), droplet_phase(t, b, col, bin, 1));
            fputc('\n', f);
        }
    }
}

void orders_write_descartes(FILE *f, const BandSet *bands, const DropletTable *tables)
{
    fputs("lambda_nm,n,k,bow_deg,t_s,t_p,dop\n", f);
    for (int band = 0; band < bands->count; band++) {
        const DropletTable *t = &tables[band];
        for (int k = 1; k <= t->max_k; k++) {
            AiryBow w = airy_bow(t->n, k);
            fprintf(f, "%.10g,%.10f,%d,%.6f,%.10e,%.10e,%.6f\n", t->lambda_nm, t->n, k, 180.0 - w.theta_deg, w.t[0],
                    w.t[1], (w.t[0] - w.t[1]) / (w.t[0] + w.t[1]));
        }
    }
}
