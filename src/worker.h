/* worker.h: one helper thread that runs jobs handed to it one at a time (C11 threads), so a
 * stage can solve two independent LPs at once on a 2-core machine.
 *
 * In:  an init function run on the new thread before any job (objects that must live on
 *      that thread are made there: GLPK keeps one environment per thread, and a problem
 *      object must be used and freed on the thread that made it), jobs (fn, arg) posted one
 *      at a time, a fini function run on the thread when stopped.
 * Out: each job's effects, in arg; tg_worker_wait returns once the posted job is done.
 * Memory: the caller owns the tg_worker and everything the functions touch; a job's arg
 *      must stay valid until tg_worker_wait returns.
 * Without a thread (threads off, or the thread could not be made: tg_worker_threaded says
 * which) init, the jobs and fini run on the calling thread, at post and stop: the same calls
 * in the same order, so results do not depend on whether a thread ran them. The job
 * functions must not touch what the caller uses between post and wait.
 */
#ifndef TG_WORKER_H
#define TG_WORKER_H

#include <threads.h>

typedef void (*tg_worker_fn)(void *ctx, void *arg);

typedef struct tg_worker {
    void *ctx;
    tg_worker_fn init, fini;
    thrd_t thread;
    mtx_t mu;
    cnd_t cv;
    int threaded; /* a thread runs the jobs */
    int started;  /* tg_worker_start ran (stop has something to undo) */
    int pending;  /* a job is posted and not yet done */
    int quit;
    tg_worker_fn fn;
    void *arg;
} tg_worker;

/* Start the worker; threaded = 0 runs everything inline. init may be NULL. */
void tg_worker_start(tg_worker *w, int threaded, tg_worker_fn init, tg_worker_fn fini, void *ctx);
/* Hand fn(ctx, arg) to the worker (inline: run it now). A job still pending is waited for
 * first. */
void tg_worker_post(tg_worker *w, tg_worker_fn fn, void *arg);
/* Until the posted job (if any) is done. */
void tg_worker_wait(tg_worker *w);
/* Wait, run fini on the worker's thread, join it. Safe on a worker never started. */
void tg_worker_stop(tg_worker *w);
static inline int tg_worker_threaded(const tg_worker *w)
{
    return w->threaded;
}

#endif
