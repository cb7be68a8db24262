/* tg_status.h: the one result enum of the library, and the error buffer.
 *
 * Contract: every fallible library call returns a tg_status and, on failure, fills the
 * caller's tg_error with a message that names the problem (file, line or element where
 * known). "The call failed" is a status; "the answer is no" (unstable, infeasible, not
 * converged) is a field of the call's result and comes with TG_OK. The library never
 * prints, exits or reads global state. A NULL tg_error is allowed and means "discard".
 */
#ifndef TG_STATUS_H
#define TG_STATUS_H

#include <stddef.h>

typedef enum tg_status {
    TG_OK = 0,
    TG_ERR_INVALID,     /* bad input: malformed file, bad value, impossible option */
    TG_ERR_IO,          /* cannot read or write a file */
    TG_ERR_NOMEM,       /* allocation failed or a count would overflow */
    TG_ERR_SOLVER,      /* a solver failed (numerical trouble, internal error) */
    TG_ERR_LIMIT,       /* a solver or size limit was reached before an answer */
    TG_ERR_INTERRUPTED, /* the caller's interrupt flag was raised */
    TG_ERR_INTERNAL     /* a broken invariant: a bug, please report */
} tg_status;

#define TG_ERROR_MAX 1024

typedef struct tg_error {
    tg_status status;
    char msg[TG_ERROR_MAX];
} tg_error;

/* Fill err (if not NULL) with a printf-style message and return status. */
tg_status tg_error_set(tg_error *err, tg_status status, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* Prefix an existing message with context ("reading x.json: ..."); returns err->status. */
tg_status tg_error_prefix(tg_error *err, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

/* A short name for a status ("invalid input", ...). Never NULL. */
const char *tg_status_name(tg_status s);

/* Interrupt flag: long stages poll *flag and stop with TG_ERR_INTERRUPTED when it is
 * non-zero. The flag belongs to the caller (the CLI sets it from a signal handler). */
typedef volatile int tg_interrupt_flag;

#endif
