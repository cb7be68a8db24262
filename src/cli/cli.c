/* cli.c: see cli.h. */
#include "cli.h"

#include <errno.h>
#include <math.h>
#include <signal.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../tg_json.h"
#include "../util.h"

tg_interrupt_flag cli_interrupted = 0;
static double g_start = -1;

static void on_signal(int sig)
{
    (void)sig;
    cli_interrupted = 1;
}

void cli_install_signals(void)
{
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);
    g_start = tg_now();
}

void cli_error(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fputs("tensegrity: error: ", stderr);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
}

void cli_warn(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fputs("tensegrity: warning: ", stderr);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
}

void cli_progress(int quiet, const char *fmt, ...)
{
    if (quiet) return;
    if (g_start < 0) g_start = tg_now();
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "[%7.2fs] ", tg_now() - g_start);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
}

int cli_fail(const tg_error *err)
{
    if (err->status == TG_ERR_INTERRUPTED) {
        cli_error("stopped by a signal (%s); no output was written", err->msg);
        return EXIT_INTERRUPTED;
    }
    cli_error("%s", err->msg);
    return EXIT_BAD;
}

int cli_too_many_nodes(const char *path, int n, int max_nodes)
{
    if (max_nodes == NO_LIMIT || n <= max_nodes) return 0;
    cli_error("%s: the design has %d nodes, more than --max-nodes %d; nothing done", path, n,
              max_nodes);
    return 1;
}

int cli_flag(char **argv, int *i, const char *name, int *out)
{
    if (strcmp(argv[*i], name) != 0) return 0;
    *out = 1;
    return 1;
}

static const char *value_of(int argc, char **argv, int *i, const char *name)
{
    if (strcmp(argv[*i], name) != 0) return NULL;
    if (*i + 1 >= argc) {
        cli_error("option %s needs a value", name);
        return (const char *)-1;
    }
    (*i)++;
    return argv[*i];
}

int cli_string(int argc, char **argv, int *i, const char *name, const char **out)
{
    const char *v = value_of(argc, argv, i, name);
    if (!v) return 0;
    if (v == (const char *)-1) return -1;
    *out = v;
    return 1;
}

int cli_double(int argc, char **argv, int *i, const char *name, double *out)
{
    const char *v = value_of(argc, argv, i, name);
    if (!v) return 0;
    if (v == (const char *)-1) return -1;
    char *end = NULL;
    errno = 0;
    double d = strtod(v, &end);
    if (end == v || *end || errno || !isfinite(d)) {
        cli_error("option %s: '%s' is not a finite number", name, v);
        return -1;
    }
    *out = d;
    return 1;
}

int cli_int(int argc, char **argv, int *i, const char *name, int *out)
{
    const char *v = value_of(argc, argv, i, name);
    if (!v) return 0;
    if (v == (const char *)-1) return -1;
    char *end = NULL;
    errno = 0;
    long d = strtol(v, &end, 10);
    if (end == v || *end || errno || d < -2147483647L || d > 2147483647L) {
        cli_error("option %s: '%s' is not an integer", name, v);
        return -1;
    }
    *out = (int)d;
    return 1;
}

int cli_u64(int argc, char **argv, int *i, const char *name, uint64_t *out)
{
    const char *v = value_of(argc, argv, i, name);
    if (!v) return 0;
    if (v == (const char *)-1) return -1;
    char *end = NULL;
    errno = 0;
    unsigned long long d = strtoull(v, &end, 10);
    if (end == v || *end || errno || v[0] == '-') {
        cli_error("option %s: '%s' is not a non-negative integer", name, v);
        return -1;
    }
    *out = (uint64_t)d;
    return 1;
}

int cli_positional(const char *cmd, const char *arg, const char **in)
{
    if (arg[0] == '-' && arg[1]) {
        cli_error("%s: unknown option %s (see tensegrity help %s)", cmd, arg, cmd);
        return -1;
    }
    if (*in) {
        cli_error("%s: one input file expected, got '%s' and '%s'", cmd, *in, arg);
        return -1;
    }
    *in = arg;
    return 0;
}

int cli_group_add(cli_groups *g, const char *opt, const char *text)
{
    if (g->n + 2 > g->cap_g) {
        g->cap_g = 2 * g->cap_g + 8;
        int *s = realloc(g->start, sizeof(int) * (size_t)g->cap_g);
        if (!s) return -1;
        g->start = s;
    }
    if (g->n == 0) g->start[0] = 0;
    const char *p = text;
    while (*p) {
        char *end = NULL;
        errno = 0;
        long v = strtol(p, &end, 10);
        if (end == p || errno || v < 0 || v > 2147483647L || (*end && *end != ',')) {
            cli_error("option %s: '%s' is not a list of node indices (I,J,K,...)", opt, text);
            return -1;
        }
        if (g->len + 1 > g->cap_n) {
            g->cap_n = 2 * g->cap_n + 16;
            int *q = realloc(g->nodes, sizeof(int) * (size_t)g->cap_n);
            if (!q) {
                cli_error("out of memory");
                return -1;
            }
            g->nodes = q;
        }
        g->nodes[g->len++] = (int)v;
        p = *end ? end + 1 : end;
    }
    g->start[++g->n] = g->len;
    return 0;
}

void cli_groups_free(cli_groups *g)
{
    free(g->start);
    free(g->nodes);
    memset(g, 0, sizeof *g);
}

int cli_max_repairs(int parsed)
{
    return parsed == CLI_UNSET ? 0 : parsed > 0 ? parsed : -1;
}

int cli_need_in_out(const char *cmd, const char *in, const char *out)
{
    if (in && out) return 0;
    cli_error("%s: %s", cmd, !in ? "no input file given" : "no output file given (-o OUT.json)");
    return 1;
}

void cli_print_meta_json(const char *meta, const char *in, const char *out, double seconds)
{
    cJSON *j = cJSON_Parse(meta);
    if (!j) return;
    cJSON_AddStringToObject(j, "input", in);
    if (out)
        cJSON_AddStringToObject(j, "output", out);
    else
        cJSON_AddNullToObject(j, "output");
    if (seconds >= 0) cJSON_AddNumberToObject(j, "seconds", seconds);
    char *t = cJSON_Print(j);
    if (t) puts(t);
    free(t);
    cJSON_Delete(j);
}

/* Measured times differ from run to run; a design file keeps everything else, so that
 * the same input and seed give the same bytes (times go to --json and the summary). */
static void strip_timings(cJSON *o)
{
    if (!cJSON_IsObject(o) && !cJSON_IsArray(o)) return;
    cJSON *c = o->child;
    while (c) {
        cJSON *next = c->next;
        size_t n = c->string ? strlen(c->string) : 0;
        if (c->string &&
            (!strcmp(c->string, "seconds") || (n > 8 && !strcmp(c->string + n - 8, "_seconds"))))
            cJSON_Delete(cJSON_DetachItemViaPointer(o, c));
        else
            strip_timings(c);
        c = next;
    }
}

static int strip_meta_timings(tg_structure *s, tg_error *err)
{
    if (!s->meta) return 0;
    cJSON *m = cJSON_Parse(s->meta);
    if (!m) return tg_error_set(err, TG_ERR_INTERNAL, "meta is not JSON");
    strip_timings(m);
    char *t = tg_json_print(m);
    cJSON_Delete(m);
    if (!t) return tg_error_set(err, TG_ERR_NOMEM, "out of memory");
    free(s->meta);
    s->meta = t;
    return 0;
}

int cli_write_design(tg_structure *s, const char *path, tg_error *err)
{
    return strip_meta_timings(s, err) || tg_structure_write(s, path, err);
}

void cli_on_simplify(void *ctx, const tg_simplify_progress *p)
{
    cli_simplify_ctx *c = ctx;
    if (p->verifying && p->retest_total > 0) {
        /* the re-test after repairs: one line per 25 cables, as above */
        if (p->retest_done % 25 != 0) return;
        char after[32];
        tg_simplify_retest_after(p, after, sizeof after);
        cli_progress(c->quiet,
                     "%sre-testing after %s: %d of up to %d kept cables tried, %d removed again",
                     c->prefix, after, p->retest_done, p->retest_total, p->retest_removed);
        return;
    }
    if (p->verifying) {
        if (p->repaired > 0)
            cli_progress(c->quiet, "%sverifying: %d removal(s) undone by repairs so far", c->prefix,
                         p->repaired);
        else
            cli_progress(c->quiet, "%sverifying the result (%d cables removed)", c->prefix,
                         p->removed);
        return;
    }
    /* One line per 25 verdicts keeps the log readable at thousands of cables. */
    if (p->tested / 25 == c->last / 25 && p->untested > 0) return;
    c->last = p->tested;
    cli_progress(c->quiet,
                 "%s%d cables tried, %d removed, %d indispensable, %d left (batch %d), %d LP "
                 "solves",
                 c->prefix, p->tested, p->removed, p->indispensable, p->untested, p->batch,
                 p->lp_solves);
}

void cli_on_stage(void *ctx, const char *stage, const char *message)
{
    const cli_stage_ctx *c = ctx;
    cli_progress(c->quiet, "%s: %s: %s", c->cmd, stage, message);
}

int cli_write_variant(tg_structure *s, const char *path, const char *key, const char *meta,
                      const char *smeta, tg_error *err)
{
    return tg_structure_meta_set(s, key, meta, err) ||
           tg_structure_meta_set(s, "simplify", smeta, err) || cli_write_design(s, path, err);
}

void cli_print_variant_json(const char *in, const char *out, const char *key, const char *meta,
                            const char *smeta, const char *why)
{
    cJSON *j = cJSON_CreateObject();
    if (!j) return;
    cJSON_AddStringToObject(j, "input", in);
    cJSON_AddItemToObject(j, key, cJSON_Parse(meta));
    if (smeta) cJSON_AddItemToObject(j, "simplify", cJSON_Parse(smeta));
    if (why) cJSON_AddStringToObject(j, "why", why);
    if (out)
        cJSON_AddStringToObject(j, "output", out);
    else
        cJSON_AddNullToObject(j, "output");
    char *t = cJSON_Print(j);
    if (t) puts(t);
    free(t);
    cJSON_Delete(j);
}
