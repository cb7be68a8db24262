/* fab_geom.h: 3-vector helpers shared by plan.c and checks.c (internal, not installed). */
#ifndef TG_FAB_GEOM_H
#define TG_FAB_GEOM_H

#include <math.h>

static inline double v3_dot(const double a[3], const double b[3])
{
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
static inline void v3_sub(double out[3], const double a[3], const double b[3])
{
    for (int i = 0; i < 3; i++)
        out[i] = a[i] - b[i];
}
static inline void v3_axpy(double out[3], const double a[3], double t, const double d[3])
{
    for (int i = 0; i < 3; i++)
        out[i] = a[i] + t * d[i];
}
static inline double v3_norm(const double a[3])
{
    return sqrt(v3_dot(a, a));
}
static inline void v3_cross(double out[3], const double a[3], const double b[3])
{
    double c[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    out[0] = c[0];
    out[1] = c[1];
    out[2] = c[2];
}
/* Normalise in place; returns the former length. */
static inline double v3_unit(double a[3])
{
    double n = v3_norm(a);
    if (n > 0)
        for (int i = 0; i < 3; i++)
            a[i] /= n;
    return n;
}
static inline double v3_dist(const double a[3], const double b[3])
{
    double d[3];
    v3_sub(d, a, b);
    return v3_norm(d);
}

#define FAB_DEG (180.0 / M_PI)

#endif
