/* test_util.h: shared helpers of the cmocka unit tests. */
#ifndef TG_TEST_UTIL_H
#define TG_TEST_UTIL_H

#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include <sys/wait.h>

/* An axis-aligned box lo..hi as a closed, outward-oriented triangle mesh: the corners
 * (x, y, z bits of the index's lower/upper choice as in the list below) into v, the 12
 * triangles into tri. */
static const int tu_box_tri[36] = {0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4,
                                   1, 2, 6, 1, 6, 5, 2, 3, 7, 2, 7, 6, 3, 0, 4, 3, 4, 7};
static inline void tu_box(double v[24], const double lo[3], const double hi[3])
{
    for (int i = 0; i < 8; i++) {
        v[3 * i] = (i == 1 || i == 2 || i == 5 || i == 6) ? hi[0] : lo[0];
        v[3 * i + 1] = (i == 2 || i == 3 || i == 6 || i == 7) ? hi[1] : lo[1];
        v[3 * i + 2] = i >= 4 ? hi[2] : lo[2];
    }
}

/* Path of the CLI of the build under test (TG_BUILD is set by tests/run.sh). */
static inline const char *tu_cli(void)
{
    static char path[4096];
    const char *b = getenv("TG_BUILD");
    snprintf(path, sizeof path, "%s/tensegrity", b ? b : "build");
    return path;
}

/* Write text to a fresh temporary file; returns its malloc'd path. */
static inline char *tu_write_temp(const char *text, const char *suffix)
{
    char tmpl[] = "/tmp/tg_test_XXXXXX";
    int fd = mkstemp(tmpl);
    if (fd < 0) return NULL;
    size_t n = strlen(text);
    if (write(fd, text, n) != (ssize_t)n) {
        close(fd);
        return NULL;
    }
    close(fd);
    char *path = malloc(strlen(tmpl) + strlen(suffix) + 1);
    sprintf(path, "%s%s", tmpl, suffix);
    if (rename(tmpl, path) != 0) {
        free(path);
        return NULL;
    }
    return path;
}

/* Run a shell command; returns its exit status (or -1). */
static inline int tu_system(const char *fmt, ...)
{
    char cmd[8192];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(cmd, sizeof cmd, fmt, ap);
    va_end(ap);
    int r = system(cmd);
    if (r == -1 || !WIFEXITED(r)) return -1;
    return WEXITSTATUS(r);
}

#endif
