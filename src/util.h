/* util.h: small shared services: seeded random numbers, whole-file read, atomic write,
 * growable text buffer, monotonic clock.
 *
 * Hand-written because each is a few lines and no Debian library offers exactly this:
 * the generator is splitmix64 (public-domain algorithm by S. Vigna), chosen because its
 * output is fully specified, so the same --seed gives the same bytes on every platform.
 * Memory: tg_read_file returns a malloc'd, NUL-terminated buffer the caller frees;
 * tg_buf owns its data until tg_buf_free.
 */
#ifndef TG_UTIL_H
#define TG_UTIL_H

#include <stdint.h>
#include <stddef.h>
#include "tg_status.h"

typedef struct tg_rng {
    uint64_t state;
} tg_rng;

void tg_rng_seed(tg_rng *r, uint64_t seed);
uint64_t tg_rng_next(tg_rng *r);
double tg_rng_uniform(tg_rng *r); /* [0, 1) with 53 random bits */
double tg_rng_range(tg_rng *r, double lo, double hi);
double tg_rng_normal(tg_rng *r);              /* standard normal (Box-Muller) */
uint64_t tg_rng_below(tg_rng *r, uint64_t n); /* uniform in [0, n), n > 0 */

/* Read a whole file; refuses files above max_bytes (0 = 1 GiB). */
tg_status tg_read_file(const char *path, size_t max_bytes, char **data, size_t *len, tg_error *err);
/* Write data to a temporary file beside path, fsync, rename over path. On failure the old
 * file at path (if any) is untouched and no temporary remains. */
tg_status tg_write_file_atomic(const char *path, const void *data, size_t len, tg_error *err);

/* Temporaries beside an output are named OUTPUT.tmp.PID.XXXXXX (and OUTPUT.old.PID.XXXXXX
 * for a previous fab folder moved aside), PID the writing process. tg_temp_template writes
 * that mkstemp/mkdtemp template (kind "tmp" or "old") into buf, which holds at least
 * strlen(path) + 40 bytes. tg_remove_stale_temps removes the temporaries of path whose
 * process no longer exists - what a SIGKILL or a crash left behind: regular files, and
 * folders holding only regular files. Best effort; returns the number removed. (In a
 * folder shared between machines a writer on another host looks dead: its write then
 * fails with an error, and nothing is corrupted.) */
void tg_temp_template(char *buf, const char *path, const char *kind);
int tg_remove_stale_temps(const char *path);

typedef struct tg_buf {
    char *data;
    size_t len, cap;
    int failed; /* an allocation failed: contents are incomplete */
} tg_buf;

void tg_buf_printf(tg_buf *b, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
void tg_buf_append(tg_buf *b, const char *s, size_t n);
void tg_buf_free(tg_buf *b);

/* The k nearest other points of each of n points (pts[3n]), brute force O(n^2 k): fine up
 * to ~1e4 points. nb[i*k + a] is point i's a-th nearest; ties go to the lower index, so
 * the lists do not depend on the platform's sort. k must be in 1..n-1. TG_ERR_NOMEM only. */
tg_status tg_knn(const double *pts, int n, int k, int *nb, tg_error *err);

/* Seconds from an arbitrary origin (CLOCK_MONOTONIC). */
double tg_now(void);

/* A library stage's progress message: formats it and hands it to fn (nothing when fn is
 * NULL). The library never prints; the CLI's fn does. */
typedef void (*tg_stage_progress)(void *ctx, const char *stage, const char *message);
void tg_say(tg_stage_progress fn, void *ctx, const char *stage, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));

#endif
