/* worker.c: see worker.h. Hand-written: a mutex, a condition variable and a job slot;
 * C11 <threads.h> is all it needs. */
#include "worker.h"

#include <string.h>

static int run(void *p)
{
    tg_worker *w = p;
    if (w->init) w->init(w->ctx, NULL);
    mtx_lock(&w->mu);
    for (;;) {
        while (!w->pending && !w->quit)
            cnd_wait(&w->cv, &w->mu);
        if (w->pending) {
            tg_worker_fn fn = w->fn;
            void *arg = w->arg;
            mtx_unlock(&w->mu);
            fn(w->ctx, arg);
            mtx_lock(&w->mu);
            w->pending = 0;
            cnd_broadcast(&w->cv);
            continue;
        }
        break; /* quit, nothing pending */
    }
    mtx_unlock(&w->mu);
    if (w->fini) w->fini(w->ctx, NULL);
    return 0;
}

void tg_worker_start(tg_worker *w, int threaded, tg_worker_fn init, tg_worker_fn fini, void *ctx)
{
    memset(w, 0, sizeof *w);
    w->ctx = ctx;
    w->init = init;
    w->fini = fini;
    w->started = 1;
    if (threaded && mtx_init(&w->mu, mtx_plain) == thrd_success) {
        if (cnd_init(&w->cv) == thrd_success) {
            if (thrd_create(&w->thread, run, w) == thrd_success) {
                w->threaded = 1;
                return;
            }
            cnd_destroy(&w->cv);
        }
        mtx_destroy(&w->mu);
    }
    if (init) init(ctx, NULL); /* inline: the calling thread is the worker */
}

void tg_worker_wait(tg_worker *w)
{
    if (!w->threaded) return;
    mtx_lock(&w->mu);
    while (w->pending)
        cnd_wait(&w->cv, &w->mu);
    mtx_unlock(&w->mu);
}

void tg_worker_post(tg_worker *w, tg_worker_fn fn, void *arg)
{
    if (!w->threaded) {
        fn(w->ctx, arg);
        return;
    }
    tg_worker_wait(w);
    mtx_lock(&w->mu);
    w->fn = fn;
    w->arg = arg;
    w->pending = 1;
    cnd_broadcast(&w->cv);
    mtx_unlock(&w->mu);
}

void tg_worker_stop(tg_worker *w)
{
    if (!w->started) return;
    w->started = 0;
    if (!w->threaded) {
        if (w->fini) w->fini(w->ctx, NULL);
        return;
    }
    mtx_lock(&w->mu);
    w->quit = 1;
    cnd_broadcast(&w->cv);
    mtx_unlock(&w->mu);
    thrd_join(w->thread, NULL);
    cnd_destroy(&w->cv);
    mtx_destroy(&w->mu);
    w->threaded = 0;
}
