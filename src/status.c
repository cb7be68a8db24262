/* status.c: tg_error helpers. */
#include "tg_status.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

tg_status tg_error_set(tg_error *err, tg_status status, const char *fmt, ...)
{
    if (err) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(err->msg, sizeof err->msg, fmt, ap);
        va_end(ap);
        err->status = status;
    }
    return status;
}

tg_status tg_error_prefix(tg_error *err, const char *fmt, ...)
{
    if (!err) return TG_ERR_INTERNAL;
    char head[TG_ERROR_MAX];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(head, sizeof head, fmt, ap);
    va_end(ap);
    /* Shift the old message right by the prefix, truncating at the buffer end. */
    size_t hl = strlen(head), ol = strlen(err->msg);
    if (hl + 2 >= sizeof err->msg) hl = sizeof err->msg - 3;
    if (hl + 2 + ol >= sizeof err->msg) ol = sizeof err->msg - hl - 3;
    memmove(err->msg + hl + 2, err->msg, ol);
    err->msg[hl + 2 + ol] = '\0';
    memcpy(err->msg, head, hl);
    err->msg[hl] = ':';
    err->msg[hl + 1] = ' ';
    return err->status;
}

const char *tg_status_name(tg_status s)
{
    switch (s) {
    case TG_OK:
        return "ok";
    case TG_ERR_INVALID:
        return "invalid input";
    case TG_ERR_IO:
        return "input/output error";
    case TG_ERR_NOMEM:
        return "out of memory";
    case TG_ERR_SOLVER:
        return "solver failure";
    case TG_ERR_LIMIT:
        return "limit reached";
    case TG_ERR_INTERRUPTED:
        return "interrupted";
    case TG_ERR_INTERNAL:
        return "internal error";
    }
    return "unknown status";
}
