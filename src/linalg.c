/* linalg.c: see linalg.h. */
#include "linalg.h"

#include <dlfcn.h>
#include <lapacke.h>
#include <stdlib.h>
#include <string.h>

tg_status tg_la_sym_eig(int n, double *a, int want_vectors, double *w, tg_error *err)
{
    if (n <= 0) return TG_OK;
    lapack_int info = LAPACKE_dsyevd(LAPACK_COL_MAJOR, want_vectors ? 'V' : 'N', 'U', n, a, n, w);
    if (info != 0)
        return tg_error_set(err, TG_ERR_SOLVER, "LAPACK dsyevd failed (info %d)", (int)info);
    return TG_OK;
}

tg_status tg_la_sym_eig_below(int n, double *a, double vu, int *count, double *w, double *z,
                              tg_error *err)
{
    *count = 0;
    if (n <= 0) return TG_OK;
    lapack_int m = 0;
    lapack_int *isuppz = malloc(sizeof(lapack_int) * 2 * (size_t)n);
    if (!isuppz) return tg_error_set(err, TG_ERR_NOMEM, "out of memory");
    /* vl must be strictly below every eigenvalue of interest; the matrices here are PSD up
     * to rounding, so any negative number below -|vu| works. */
    double vl = -1.0 - (vu < 0 ? -vu : vu);
    lapack_int info = LAPACKE_dsyevr(LAPACK_COL_MAJOR, 'V', 'V', 'U', n, a, n, vl, vu, 0, 0, 0.0,
                                     &m, w, z, n, isuppz);
    free(isuppz);
    if (info != 0)
        return tg_error_set(err, TG_ERR_SOLVER, "LAPACK dsyevr failed (info %d)", (int)info);
    *count = (int)m;
    return TG_OK;
}

tg_status tg_la_orthonormal_basis(int m, int k, double *a, double tol, int *rank, tg_error *err)
{
    *rank = 0;
    if (m <= 0 || k <= 0) return TG_OK;
    int mn = m < k ? m : k;
    double *s = malloc(sizeof(double) * (size_t)mn);
    double *u = malloc(sizeof(double) * (size_t)m * (size_t)mn);
    double *vt = malloc(sizeof(double) * (size_t)mn * (size_t)k);
    if (!s || !u || !vt) {
        free(s);
        free(u);
        free(vt);
        return tg_error_set(err, TG_ERR_NOMEM, "out of memory");
    }
    lapack_int info = LAPACKE_dgesdd(LAPACK_COL_MAJOR, 'S', m, k, a, m, s, u, m, vt, mn);
    tg_status st = TG_OK;
    if (info != 0) {
        st = tg_error_set(err, TG_ERR_SOLVER, "LAPACK dgesdd failed (info %d)", (int)info);
    } else {
        int r = 0;
        while (r < mn && s[r] > tol * s[0])
            r++;
        memcpy(a, u, sizeof(double) * (size_t)m * (size_t)r);
        *rank = r;
    }
    free(s);
    free(u);
    free(vt);
    return st;
}

tg_status tg_la_lstsq(int m, int k, double *a, double *b, tg_error *err)
{
    int mk = m > k ? m : k;
    double *s = malloc(sizeof(double) * (size_t)(mk > 0 ? mk : 1));
    if (!s) return tg_error_set(err, TG_ERR_NOMEM, "out of memory");
    lapack_int rank = 0;
    lapack_int info = LAPACKE_dgelsd(LAPACK_COL_MAJOR, m, k, 1, a, m > 0 ? m : 1, b,
                                     mk > 0 ? mk : 1, s, 1e-12, &rank);
    free(s);
    if (info != 0)
        return tg_error_set(err, TG_ERR_SOLVER, "LAPACK dgelsd failed (info %d)", (int)info);
    return TG_OK;
}

tg_status tg_la_solve(int n, int nrhs, double *a, double *b, tg_error *err)
{
    lapack_int *ipiv = malloc(sizeof(lapack_int) * (size_t)(n > 0 ? n : 1));
    if (!ipiv) return tg_error_set(err, TG_ERR_NOMEM, "out of memory");
    lapack_int info = LAPACKE_dgesv(LAPACK_COL_MAJOR, n, nrhs, a, n, ipiv, b, n);
    free(ipiv);
    if (info > 0)
        return tg_error_set(err, TG_ERR_INVALID, "singular linear system (pivot %d)", (int)info);
    if (info < 0)
        return tg_error_set(err, TG_ERR_SOLVER, "LAPACK dgesv failed (info %d)", (int)info);
    return TG_OK;
}

void tg_quat_rotation(const double q[4], double R[9])
{
    double a = q[0], b = q[1], c = q[2], d = q[3];
    R[0] = a * a + b * b - c * c - d * d;
    R[1] = 2 * (b * c - a * d);
    R[2] = 2 * (b * d + a * c);
    R[3] = 2 * (b * c + a * d);
    R[4] = a * a - b * b + c * c - d * d;
    R[5] = 2 * (c * d - a * b);
    R[6] = 2 * (b * d - a * c);
    R[7] = 2 * (c * d + a * b);
    R[8] = a * a - b * b - c * c + d * d;
}

int tg_la_set_threads(int n)
{
    void *self = dlopen(NULL, RTLD_NOW);
    if (!self) return 0;
    void *sym = dlsym(self, "openblas_set_num_threads");
    if (sym) {
        void (*set)(int);
        memcpy(&set, &sym, sizeof set); /* POSIX: a dlsym result may be a function */
        set(n);
    }
    dlclose(self);
    return sym != NULL;
}

tg_status tg_la_point_axes(const double *p, const int *idx, int m, double c[3], double axes[9],
                           double w[3], tg_error *err)
{
    c[0] = c[1] = c[2] = 0;
    for (int j = 0; j < m; j++)
        for (int k = 0; k < 3; k++)
            c[k] += p[3 * (idx ? idx[j] : j) + k] / m;
    memset(axes, 0, sizeof(double) * 9);
    for (int j = 0; j < m; j++) {
        const double *x = p + 3 * (idx ? idx[j] : j);
        for (int r = 0; r < 3; r++)
            for (int q = 0; q < 3; q++)
                axes[3 * q + r] += (x[r] - c[r]) * (x[q] - c[q]);
    }
    return tg_la_sym_eig(3, axes, 1, w, err);
}
