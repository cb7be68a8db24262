/* util.c: see util.h. */
#include "util.h"

#include <dirent.h>
#include <errno.h>
#include <fcntl.h>
#include <limits.h>
#include <math.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

void tg_rng_seed(tg_rng *r, uint64_t seed)
{
    r->state = seed ^ 0x6a09e667f3bcc909ULL;
}

uint64_t tg_rng_next(tg_rng *r)
{
    uint64_t z = (r->state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

double tg_rng_uniform(tg_rng *r)
{
    return (double)(tg_rng_next(r) >> 11) * 0x1.0p-53;
}

double tg_rng_range(tg_rng *r, double lo, double hi)
{
    return lo + (hi - lo) * tg_rng_uniform(r);
}

double tg_rng_normal(tg_rng *r)
{
    double u1 = tg_rng_uniform(r), u2 = tg_rng_uniform(r);
    if (u1 < 1e-300) u1 = 1e-300;
    return sqrt(-2.0 * log(u1)) * cos(6.283185307179586476925 * u2);
}

uint64_t tg_rng_below(tg_rng *r, uint64_t n)
{
    /* Rejection keeps the draw exactly uniform (no modulo bias). */
    uint64_t lim = UINT64_MAX - UINT64_MAX % n;
    uint64_t x;
    do
        x = tg_rng_next(r);
    while (x >= lim);
    return x % n;
}

tg_status tg_read_file(const char *path, size_t max_bytes, char **data, size_t *len, tg_error *err)
{
    *data = NULL;
    *len = 0;
    if (max_bytes == 0) max_bytes = (size_t)1 << 30;
    FILE *f = fopen(path, "rb");
    if (!f) return tg_error_set(err, TG_ERR_IO, "%s: cannot open: %s", path, strerror(errno));
    size_t cap = 65536, n = 0;
    char *buf = malloc(cap + 1);
    if (!buf) {
        fclose(f);
        return tg_error_set(err, TG_ERR_NOMEM, "%s: out of memory", path);
    }
    for (;;) {
        if (n == cap) {
            if (cap >= max_bytes) {
                free(buf);
                fclose(f);
                return tg_error_set(err, TG_ERR_INVALID, "%s: file larger than %zu bytes", path,
                                    max_bytes);
            }
            size_t ncap = cap * 2 > max_bytes ? max_bytes : cap * 2;
            char *nb = realloc(buf, ncap + 1);
            if (!nb) {
                free(buf);
                fclose(f);
                return tg_error_set(err, TG_ERR_NOMEM, "%s: out of memory", path);
            }
            buf = nb;
            cap = ncap;
        }
        size_t got = fread(buf + n, 1, cap - n, f);
        n += got;
        if (got == 0) {
            if (ferror(f)) {
                free(buf);
                fclose(f);
                return tg_error_set(err, TG_ERR_IO, "%s: read error", path);
            }
            break;
        }
    }
    fclose(f);
    buf[n] = '\0';
    *data = buf;
    *len = n;
    return TG_OK;
}

void tg_temp_template(char *buf, const char *path, const char *kind)
{
    sprintf(buf, "%s.%s.%ld.XXXXXX", path, kind, (long)getpid());
}

/* Remove a folder that holds regular files only; -1 (and nothing removed but files)
 * otherwise. */
static int remove_flat(const char *dir)
{
    DIR *d = opendir(dir);
    if (!d) return -1;
    size_t dl = strlen(dir);
    int rc = 0;
    struct dirent *e;
    while ((e = readdir(d))) {
        if (!strcmp(e->d_name, ".") || !strcmp(e->d_name, "..")) continue;
        char *p = malloc(dl + strlen(e->d_name) + 2);
        struct stat sb;
        if (!p) continue;
        sprintf(p, "%s/%s", dir, e->d_name);
        if (lstat(p, &sb) != 0 || !S_ISREG(sb.st_mode) || unlink(p) != 0) rc = -1;
        free(p);
    }
    closedir(d);
    return rc == 0 && rmdir(dir) == 0 ? 0 : -1;
}

int tg_remove_stale_temps(const char *path)
{
    const char *slash = strrchr(path, '/');
    char *dir = slash ? strndup(path, (size_t)(slash - path) + (slash == path)) : strdup(".");
    const char *base = slash ? slash + 1 : path;
    size_t bl = strlen(base);
    int removed = 0;
    DIR *d = dir && bl ? opendir(dir) : NULL;
    struct dirent *e;
    while (d && (e = readdir(d))) {
        const char *n = e->d_name;
        if (strncmp(n, base, bl) != 0 || n[bl] != '.' ||
            (strncmp(n + bl + 1, "tmp.", 4) != 0 && strncmp(n + bl + 1, "old.", 4) != 0))
            continue;
        char *end = NULL;
        long pid = strtol(n + bl + 5, &end, 10);
        if (pid <= 0 || !end || *end != '.' || strlen(end + 1) != 6 || pid == (long)getpid())
            continue;
        if (kill((pid_t)pid, 0) == 0 || errno != ESRCH)
            continue; /* the writer is alive (or not ours to ask): its temporary is in use */
        char *p = malloc(strlen(dir) + strlen(n) + 2);
        struct stat sb;
        if (!p) continue;
        sprintf(p, "%s/%s", dir, n);
        if (lstat(p, &sb) == 0 && ((S_ISREG(sb.st_mode) && unlink(p) == 0) ||
                                   (S_ISDIR(sb.st_mode) && remove_flat(p) == 0)))
            removed++;
        free(p);
    }
    if (d) closedir(d);
    free(dir);
    return removed;
}

tg_status tg_write_file_atomic(const char *path, const void *data, size_t len, tg_error *err)
{
    size_t pl = strlen(path);
    char *tmp = malloc(pl + 40);
    if (!tmp) return tg_error_set(err, TG_ERR_NOMEM, "out of memory");
    tg_remove_stale_temps(path);
    tg_temp_template(tmp, path, "tmp");
    int fd = mkstemp(tmp);
    if (fd < 0) {
        tg_status st = tg_error_set(err, TG_ERR_IO, "%s: cannot create a temporary file: %s", path,
                                    strerror(errno));
        free(tmp);
        return st;
    }
    const char *p = data;
    size_t left = len;
    while (left > 0) {
        ssize_t w = write(fd, p, left);
        if (w < 0) {
            if (errno == EINTR) continue;
            goto fail;
        }
        p += w;
        left -= (size_t)w;
    }
    if (fsync(fd) != 0 && errno != EINVAL) goto fail;
    /* mkstemp creates 0600; a design file is an ordinary document. */
    mode_t um = umask(0);
    umask(um);
    fchmod(fd, 0666 & ~um);
    if (close(fd) != 0) {
        fd = -1;
        goto fail;
    }
    fd = -1;
    if (rename(tmp, path) != 0) goto fail;
    free(tmp);
    return TG_OK;
fail:;
    tg_status st = tg_error_set(err, TG_ERR_IO, "%s: cannot write: %s", path, strerror(errno));
    if (fd >= 0) close(fd);
    unlink(tmp);
    free(tmp);
    return st;
}

static int buf_reserve(tg_buf *b, size_t extra)
{
    if (b->failed) return 0;
    if (b->len + extra + 1 <= b->cap) return 1;
    size_t ncap = b->cap ? b->cap : 256;
    while (ncap < b->len + extra + 1)
        ncap *= 2;
    char *nd = realloc(b->data, ncap);
    if (!nd) {
        b->failed = 1;
        return 0;
    }
    b->data = nd;
    b->cap = ncap;
    return 1;
}

void tg_buf_append(tg_buf *b, const char *s, size_t n)
{
    if (!buf_reserve(b, n)) return;
    memcpy(b->data + b->len, s, n);
    b->len += n;
    b->data[b->len] = '\0';
}

void tg_buf_printf(tg_buf *b, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    int n = vsnprintf(NULL, 0, fmt, ap);
    va_end(ap);
    if (n < 0 || !buf_reserve(b, (size_t)n)) {
        b->failed = 1;
        return;
    }
    va_start(ap, fmt);
    vsnprintf(b->data + b->len, (size_t)n + 1, fmt, ap);
    va_end(ap);
    b->len += (size_t)n;
}

void tg_buf_free(tg_buf *b)
{
    free(b->data);
    b->data = NULL;
    b->len = b->cap = 0;
    b->failed = 0;
}

double tg_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

tg_status tg_knn(const double *pts, int n, int k, int *nb, tg_error *err)
{
    double *d = malloc(sizeof(double) * (size_t)n);
    int *ord = malloc(sizeof(int) * (size_t)n);
    if (!d || !ord) {
        free(d);
        free(ord);
        return tg_error_set(err, TG_ERR_NOMEM, "out of memory (nearest neighbours of %d points)",
                            n);
    }
    for (int i = 0; i < n; i++) {
        int m = 0;
        for (int j = 0; j < n; j++)
            if (j != i) {
                double x = pts[3 * i] - pts[3 * j], y = pts[3 * i + 1] - pts[3 * j + 1],
                       z = pts[3 * i + 2] - pts[3 * j + 2];
                d[j] = sqrt(x * x + y * y + z * z);
                ord[m++] = j;
            }
        /* partial selection sort: k is small */
        for (int a = 0; a < k; a++) {
            int best = a;
            for (int b = a + 1; b < m; b++)
                if (d[ord[b]] < d[ord[best]] || (d[ord[b]] == d[ord[best]] && ord[b] < ord[best]))
                    best = b;
            int t = ord[a];
            ord[a] = ord[best];
            ord[best] = t;
            nb[(size_t)i * k + a] = ord[a];
        }
    }
    free(d);
    free(ord);
    return TG_OK;
}

void tg_say(tg_stage_progress fn, void *ctx, const char *stage, const char *fmt, ...)
{
    if (!fn) return;
    char msg[512];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    fn(ctx, stage, msg);
}
