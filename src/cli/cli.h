/* cli.h: shared helpers of the command-line front end (option parsing, messages).
 * The CLI is a thin layer: it parses options, calls the library, prints, and maps
 * outcomes to exit codes: 0 success, 1 "the answer is no", 2 invalid input or usage,
 * 130 interrupted. */
#ifndef TG_CLI_H
#define TG_CLI_H

#include <limits.h>
#include <stdint.h>
#include "../simplify.h"
#include "../structure.h"
#include "../tg_status.h"

enum { EXIT_NO = 1, EXIT_BAD = 2, EXIT_INTERRUPTED = 130 };

/* "Option not given" for integer options (cli_int never yields it). */
#define NO_LIMIT (-2147483647 - 1)

typedef struct cli_cmd {
    const char *name;
    const char *summary;
    int (*run)(int argc, char **argv);
    void (*usage)(void);
} cli_cmd;

extern tg_interrupt_flag cli_interrupted;
void cli_install_signals(void);

void cli_error(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
void cli_warn(const char *fmt, ...) __attribute__((format(printf, 1, 2)));
/* Progress on stderr with elapsed seconds since start; silenced by quiet. */
void cli_progress(int quiet, const char *fmt, ...) __attribute__((format(printf, 2, 3)));
/* Exit code for a failed library call (2 for input, 130 interrupted, ...), after
 * printing its message. */
int cli_fail(const tg_error *err);
/* --max-nodes: 1 (after printing why) when a design of n nodes exceeds max_nodes, which
 * is NO_LIMIT when the option was not given. */
int cli_too_many_nodes(const char *path, int n, int max_nodes);

/* Option helpers: *i indexes argv; on a match they advance *i past the value. They
 * print the problem and return -1 on a bad value, 1 on a match, 0 when not this option. */
int cli_flag(char **argv, int *i, const char *name, int *out);
int cli_double(int argc, char **argv, int *i, const char *name, double *out);
int cli_int(int argc, char **argv, int *i, const char *name, int *out);
int cli_u64(int argc, char **argv, int *i, const char *name, uint64_t *out);
int cli_string(int argc, char **argv, int *i, const char *name, const char **out);
/* A positional argument of command `cmd`: refuses an unknown option and a second input
 * file (printing why, returns -1), else stores arg in *in and returns 0. */
int cli_positional(const char *cmd, const char *arg, const char **in);

/* 1 (after printing which is missing) when a command was given no input or no -o. */
int cli_need_in_out(const char *cmd, const char *in, const char *out);
/* A repairs count as parsed (CLI_UNSET: not given; validated >= 0) as
 * tg_simplify_options.max_repairs (0 = the default, < 0 = none). */
#define CLI_UNSET INT_MIN
int cli_max_repairs(int parsed);
/* --json output of a command whose result is one meta object (JSON text): that object
 * with "input", "output" (null when nothing was written) and, when seconds >= 0,
 * "seconds", printed on stdout. */
void cli_print_meta_json(const char *meta, const char *in, const char *out, double seconds);

/* The result of a command that makes a design and simplifies it (truss, support): set
 * meta[key] = meta and meta.simplify = smeta, then cli_write_design. Nonzero on failure. */
int cli_write_variant(tg_structure *s, const char *path, const char *key, const char *meta,
                      const char *smeta, tg_error *err);
/* Their --json report: {"input", key: meta, "simplify": smeta (when given), "why" (when
 * given), "output": the path or null}, printed on stdout. */
void cli_print_variant_json(const char *in, const char *out, const char *key, const char *meta,
                            const char *smeta, const char *why);

/* Write a design file without the measured times in its meta (keys "seconds" and
 * "*_seconds", at any depth): same input and seed, same bytes. Nonzero on failure (err). */
int cli_write_design(tg_structure *s, const char *path, tg_error *err);

/* Progress callbacks shared by the commands. cli_on_simplify (simplify.h's callback): one
 * line per 25 verdicts, "<prefix>N cables tried, ..."; ctx is a cli_simplify_ctx with
 * last = -1. cli_on_stage (a library's tg_stage_progress): "<cmd>: <stage>: <message>";
 * ctx is a cli_stage_ctx. */
typedef struct cli_simplify_ctx {
    const char *prefix;
    int quiet, last;
} cli_simplify_ctx;
void cli_on_simplify(void *ctx, const tg_simplify_progress *p);
typedef struct cli_stage_ctx {
    const char *cmd;
    int quiet;
} cli_stage_ctx;
void cli_on_stage(void *ctx, const char *stage, const char *message);

/* Node groups given as repeated options "I,J,K,..." (--planar, --keep-shape): group k is
 * nodes[start[k] .. start[k+1]-1]. Zero-initialise; cli_groups_free releases it. */
typedef struct cli_groups {
    int n, cap_g, cap_n, len;
    int *start, *nodes;
} cli_groups;
/* Append the group in `text` (option `opt`, for messages); -1 after printing why. */
int cli_group_add(cli_groups *g, const char *opt, const char *text);
void cli_groups_free(cli_groups *g);

#endif
