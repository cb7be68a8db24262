/* parts.c: the parts of a build, their defaults and checks, and lengths with units.
 * See fab.h. Millimetres and centimetres divide by an exact power of ten (60mm is the
 * double nearest 0.06, not 60 * 0.001); inches and feet multiply by their exact
 * definitions (0.0254 m, 0.3048 m). */
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fab.h"

typedef struct unit_def {
    const char *name;
    double mul, div; /* metres = value * mul / div */
} unit_def;

static const unit_def UNITS[] = {
    {"mm", 1, 1000}, {"cm", 1, 100}, {"m", 1, 1}, {"in", 0.0254, 1}, {"ft", 0.3048, 1},
};
#define N_UNITS (sizeof UNITS / sizeof UNITS[0])

static const unit_def *find_unit(const char *name)
{
    for (size_t k = 0; k < N_UNITS; k++)
        if (!strcmp(UNITS[k].name, name)) return &UNITS[k];
    return NULL;
}

static double to_metres(const unit_def *u, double v)
{
    return v * u->mul / u->div;
}
static double from_metres(const unit_def *u, double m)
{
    return m * u->div / u->mul;
}

double tg_fab_unit_metres(const char *unit)
{
    const unit_def *u = unit ? find_unit(unit) : NULL;
    return u ? to_metres(u, 1.0) : 0.0;
}

/* The bounds get a relative slack of 1e-9 so that a length formatted in another unit
 * (exact to an ulp or two) always parses back, even at a bound. */
static int length_in_range(double m)
{
    double a = fabs(m);
    return a == 0 || (a >= TG_FAB_LENGTH_MIN * (1 - 1e-9) && a <= TG_FAB_LENGTH_MAX * (1 + 1e-9));
}

tg_status tg_fab_parse_length(const char *text, double *metres, tg_error *err)
{
    if (!text || !*text)
        return tg_error_set(err, TG_ERR_INVALID, "empty length (expected e.g. 60mm, 2.3m, 0.5in)");
    char *end = NULL;
    errno = 0;
    double v = strtod(text, &end);
    if (end == text || errno || !isfinite(v))
        return tg_error_set(err, TG_ERR_INVALID,
                            "'%s' is not a length (expected a number and mm, cm, m, in or ft)",
                            text);
    while (isspace((unsigned char)*end))
        end++;
    if (!*end) {
        if (!length_in_range(v))
            return tg_error_set(err, TG_ERR_INVALID,
                                "'%s' is out of range (lengths are 0 or from %g m to %g m)", text,
                                TG_FAB_LENGTH_MIN, TG_FAB_LENGTH_MAX);
        *metres = v;
        return TG_OK;
    }
    const unit_def *u = find_unit(end);
    if (!u)
        return tg_error_set(err, TG_ERR_INVALID,
                            "'%s': unknown length unit '%s' (use mm, cm, m, in or ft)", text, end);
    *metres = to_metres(u, v);
    if (!length_in_range(*metres))
        return tg_error_set(err, TG_ERR_INVALID,
                            "'%s' is out of range (lengths are 0 or from %g m to %g m)", text,
                            TG_FAB_LENGTH_MIN, TG_FAB_LENGTH_MAX);
    return TG_OK;
}

tg_status tg_fab_format_length(double metres, const char *unit, char *buf, size_t size,
                               tg_error *err)
{
    const unit_def *u = unit ? find_unit(unit) : NULL;
    if (!u) return tg_error_set(err, TG_ERR_INVALID, "unknown length unit '%s'", unit ? unit : "");
    if (!isfinite(metres) || size < 48)
        return tg_error_set(err, TG_ERR_INVALID, "cannot format length %g", metres);
    double v0 = from_metres(u, metres);
    /* 1e308 m is finite but overflows in mm: refuse rather than write "infmm". */
    if (!isfinite(v0))
        return tg_error_set(err, TG_ERR_INVALID, "length %g m is out of range in %s", metres,
                            u->name);
    /* The unit conversion may round: among v0 and its neighbours within 4 ulps, take the
     * shortest text that converts back to exactly `metres`. */
    double cands[9];
    cands[0] = v0;
    double up = v0, down = v0;
    for (int k = 1; k <= 4; k++) {
        up = nextafter(up, INFINITY);
        down = nextafter(down, -INFINITY);
        cands[2 * k - 1] = up;
        cands[2 * k] = down;
    }
    double best = cands[0], best_err = INFINITY;
    for (int prec = 1; prec <= 17; prec++)
        for (int c = 0; c < 9; c++) {
            char t[40];
            snprintf(t, sizeof t, "%.*g", prec, cands[c]);
            /* plain decimals for workshop-sized numbers: "60mm", not "6e+01mm" */
            if (strchr(t, 'e') && fabs(cands[c]) >= 1e-4 && fabs(cands[c]) < 1e15) continue;
            double e = fabs(to_metres(u, strtod(t, NULL)) - metres);
            if (e == 0) {
                snprintf(buf, size, "%s%s", t, u->name);
                return TG_OK;
            }
            if (prec == 17 && e < best_err) {
                best_err = e;
                best = cands[c];
            }
        }
    /* No text reaches `metres` exactly (the conversion maps a coarser grid of doubles
     * onto a finer one): the closest, within an ulp or two. */
    snprintf(buf, size, "%.17g%s", best, u->name);
    return TG_OK;
}

void tg_fab_parts_default(tg_fab_parts *p)
{
    memset(p, 0, sizeof *p);
    p->scale = 1.0;
    p->tube_od = 0.060;
    p->tube_wall = 0.002;
    p->tube_density = 8000;
    p->tube_modulus = 193e9;
    p->buckling_factor = 3;
    p->cable_d = 0.004;
    p->cable_modulus = 120e9;
    p->cable_area = 0;
    p->hole_d = 0.0065;
    p->terminal_allowance = 0.040;
    p->loop_allowance = 0;
    p->edge_distance = 0.010;
    p->min_ligament = 0.006;
    p->min_insertion_deg = 20;
    p->clearance = 0.005;
    p->pretension = 1000;
    p->length_bin = 0.002;
}

double tg_fab_euler_load(const tg_fab_parts *p, double length)
{
    double D = p->tube_od, d = p->tube_od - 2 * p->tube_wall;
    double I = M_PI * (D * D * D * D - d * d * d * d) / 64;
    return M_PI * M_PI * p->tube_modulus * I / (length * length);
}

double tg_fab_cable_area(const tg_fab_parts *p)
{
    if (p->cable_area > 0) return p->cable_area;
    return TG_FAB_FILL_FACTOR * M_PI * p->cable_d * p->cable_d / 4;
}

static tg_status need(int ok, tg_error *err, const char *what, double v)
{
    if (ok) return TG_OK;
    return tg_error_set(err, TG_ERR_INVALID, "%s (got %g)", what, v);
}

tg_status tg_fab_parts_validate(const tg_fab_parts *p, tg_error *err)
{
    tg_status st;
#define NEED(cond, what, v)                                                                        \
    if ((st = need(isfinite(v) && (cond), err, what, v))) return st;
    NEED(p->scale > 0, "scale must be a positive length per design unit", p->scale);
    NEED(p->tube_od > 0, "--tube-od must be positive", p->tube_od);
    NEED(p->tube_wall > 0 && p->tube_wall <= p->tube_od / 2,
         "--tube-wall must be positive and at most half the outer diameter", p->tube_wall);
    NEED(p->tube_density > 0, "--tube-density must be positive (kg/m^3)", p->tube_density);
    NEED(p->tube_modulus > 0, "--tube-modulus must be positive (Pa)", p->tube_modulus);
    NEED(p->buckling_factor >= 1, "--buckling-factor must be at least 1", p->buckling_factor);
    NEED(p->cable_d > 0, "--cable-d must be positive", p->cable_d);
    NEED(p->cable_modulus > 0, "--cable-modulus must be positive (Pa)", p->cable_modulus);
    NEED(p->cable_area >= 0 && p->cable_area <= M_PI * p->cable_d * p->cable_d / 4,
         "--cable-area must be positive and at most the full section pi d^2/4 (m^2)",
         p->cable_area);
    NEED(p->hole_d > 0 && p->hole_d < p->tube_od,
         "--hole-d must be positive and smaller than the tube diameter", p->hole_d);
    NEED(p->hole_d >= p->cable_d, "--hole-d must be at least the cable diameter", p->hole_d);
    NEED(p->terminal_allowance >= 0, "--terminal-allowance must not be negative",
         p->terminal_allowance);
    NEED(p->loop_allowance >= 0, "--loop-allowance must not be negative", p->loop_allowance);
    NEED(p->edge_distance >= 0, "--edge-distance must not be negative", p->edge_distance);
    NEED(p->min_ligament >= 0, "--min-ligament must not be negative", p->min_ligament);
    NEED(p->min_insertion_deg >= 0 && p->min_insertion_deg < 90,
         "--min-insertion must be in [0, 90) degrees", p->min_insertion_deg);
    NEED(p->clearance >= 0, "--clearance must not be negative", p->clearance);
    NEED(p->pretension > 0, "--pretension must be positive (N)", p->pretension);
    NEED(p->length_bin >= 0, "--length-bin must not be negative", p->length_bin);
#undef NEED
    return TG_OK;
}
