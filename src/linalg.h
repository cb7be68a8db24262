/* linalg.h: the dense linear algebra the stages need, on LAPACKE/OpenBLAS. linalg.c is the
 * only file that includes <lapacke.h>.
 *
 * Matrices are column-major, n x n (or m x k) double arrays owned by the caller; a routine
 * that says "overwrites" destroys its input. Errors from LAPACK (info != 0) become
 * TG_ERR_SOLVER with the routine's name.
 */
#ifndef TG_LINALG_H
#define TG_LINALG_H

#include "tg_status.h"

/* All eigenvalues w[0..n-1] (ascending) of the symmetric matrix a (overwrites a; with
 * want_vectors the columns of a become the orthonormal eigenvectors). dsyevd. */
tg_status tg_la_sym_eig(int n, double *a, int want_vectors, double *w, tg_error *err);

/* Principal axes of the points p[3 idx[j]] (idx NULL: p[3 j]), j < m: their centroid c, the
 * eigenvalues w (ascending) of their scatter matrix sum (x - c)(x - c)^T and its
 * orthonormal eigenvectors as the columns of axes (column 0: the least-squares plane's
 * normal). */
tg_status tg_la_point_axes(const double *p, const int *idx, int m, double c[3], double axes[9],
                           double w[3], tg_error *err);

/* The rotation matrix R (row-major) of the unit quaternion q = (w, x, y, z). */
void tg_quat_rotation(const double q[4], double R[9]);

/* The eigenpairs of symmetric a with eigenvalue <= vu (overwrites a). On return
 * *count pairs: w[0..count-1] ascending and z (n x count, column-major; the caller gives
 * room for n*n). dsyevr with RANGE='V'. */
tg_status tg_la_sym_eig_below(int n, double *a, double vu, int *count, double *w, double *z,
                              tg_error *err);

/* Orthonormal basis of the column space of a (m x k, overwrites a): the first *rank
 * columns of a become the left singular vectors whose singular value exceeds
 * tol * (largest). dgesdd. */
tg_status tg_la_orthonormal_basis(int m, int k, double *a, double tol, int *rank, tg_error *err);

/* Solve a x = b for n x n a and nrhs right-hand sides (overwrites a; b becomes x). dgesv.
 * A singular a is TG_ERR_INVALID. */
tg_status tg_la_solve(int n, int nrhs, double *a, double *b, tg_error *err);

/* Least squares: the x (k entries) of least norm minimising |a x - b| for m x k a of any
 * rank (overwrites a; b has room for max(m, k) entries, its first k become x). dgelsd,
 * singular values under 1e-12 of the largest count as zero. */
tg_status tg_la_lstsq(int m, int k, double *a, double *b, tg_error *err);

/* Ask the BLAS for n threads: calls OpenBLAS's openblas_set_num_threads when the process
 * has it (looked up at run time, so another BLAS links too); returns 1 if it did. A
 * process-wide setting: for a program's main, never for the library's stages. */
int tg_la_set_threads(int n);

#endif
