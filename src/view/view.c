/* SPDX-License-Identifier: GPL-3.0-or-later */
/* view.c: the live view's life: its step hook makes a frame at most fps times a wall-clock
 * second while someone watches and swaps it into the mailbox without waiting; the server reads
 * it from there. */
#include "view_internal.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

struct bl_view {
  bl_sim *sim;
  bl_view_server *server;
  bl_view_mailbox mb;
  bl_view_buf back; /* the frame being made, swapped with mb.front */
  double period;    /* wall seconds between frames */
  double next;      /* wall time of the next frame */
  unsigned long frames;
  double cost, cpu_done; /* the last frame's CPU time, and this thread's CPU clock after it */
  double making;         /* CPU time spent making frames, published or dropped */
  int port;
};

static double wall_now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* CPU time of this thread: what making frames costs, whatever else the machine runs. */
static double thread_cpu(void) {
  struct timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* Makes a frame and publishes it if no stream holds the lock; a busy lock drops the frame (the
 * next step tries again): the simulation never waits for a browser. Returns 1 if published. */
static int publish(bl_view *v, double wall, double cpu) {
  bl_view_frame(v->sim, v->mb.seq + 1, wall, &v->back);
  double done = thread_cpu();
  v->cost = done - cpu, v->cpu_done = done, v->making += v->cost;
  if (v->back.failed || pthread_mutex_trylock(&v->mb.lock)) return 0;
  bl_view_buf t = v->mb.front;
  v->mb.front = v->back, v->back = t;
  v->mb.seq++;
  v->mb.making = v->making; /* what the view costs the run, for /status */
  pthread_cond_broadcast(&v->mb.fresh);
  pthread_mutex_unlock(&v->mb.lock);
  v->frames++;
  return 1;
}

/* Every step: one atomic load when nobody watches, a clock read when someone does. When a
 * frame is due, the CPU budget: since the last frame the simulation thread must have run
 * 1/BUDGET times what that frame cost (a big system, or a machine so busy that the run gets a
 * fraction of a core: fewer frames, never a run slowed by more than BUDGET). */
#define BUDGET 0.02
static bl_status view_tick(void *user, bl_sim *sim) {
  (void)sim;
  bl_view *v = user;
  if (atomic_load_explicit(&v->mb.watchers, memory_order_relaxed) == 0) return BL_OK;
  double wall = wall_now();
  if (wall < v->next) return BL_OK;
  double cpu = thread_cpu();
  if (cpu - v->cpu_done < v->cost / BUDGET || publish(v, wall, cpu)) v->next = wall + v->period;
  return BL_OK;
}

static void view_end(bl_view *v) {
  pthread_mutex_lock(&v->mb.lock);
  v->mb.closing = 1;
  pthread_cond_broadcast(&v->mb.fresh);
  pthread_mutex_unlock(&v->mb.lock);
  bl_view_server_stop(v->server); /* joins the streams, which see closing */
  pthread_cond_destroy(&v->mb.fresh);
  pthread_mutex_destroy(&v->mb.lock);
  bl_view_buf_free(&v->mb.front);
  bl_view_buf_free(&v->back);
  free(v);
}

static void view_close_hook(void *user) { view_end(user); }

bl_status bl_view_open(bl_sim *sim, int port, double fps, bl_view **out) {
  *out = NULL;
  char err[256];
  if (port < 0 || port > 65535) {
    snprintf(err, sizeof err, "view: port must be 0 (any free one) to 65535 (got %d)", port);
    return bl_sim_set_error(sim, BL_EINVAL, err);
  }
  if (!(fps > 0 && fps <= 60)) {
    snprintf(err, sizeof err, "view: fps must be in (0, 60] frames a second (got %g)", fps);
    return bl_sim_set_error(sim, BL_EINVAL, err);
  }
  if (bl_sim_view(sim)) return bl_sim_set_error(sim, BL_EINVAL, "view: this simulation has one");
  bl_view *v = calloc(1, sizeof *v);
  if (!v) return bl_sim_set_error(sim, BL_ENOMEM, "view: out of memory");
  v->sim = sim, v->period = 1 / fps, v->port = port;
  pthread_mutex_init(&v->mb.lock, NULL);
  pthread_cond_init(&v->mb.fresh, NULL);
  atomic_init(&v->mb.watchers, 0);
  v->server = bl_view_server_start(&v->mb, &v->port, err, sizeof err);
  bl_status st = v->server ? bl_sim_add_hook(sim, (bl_hook){view_tick, view_close_hook, v})
                           : bl_sim_set_error(sim, BL_EIO, err);
  if (st != BL_OK) {
    view_end(v);
    return st;
  }
  bl_view_snapshot(v);
  *out = v;
  return BL_OK;
}

bl_view *bl_sim_view(const bl_sim *sim) { return bl_sim_hook_user(sim, view_tick); }

void bl_view_close(bl_view *v) {
  bl_sim_remove_hook(v->sim, view_tick, v);
  view_end(v);
}

int bl_view_port(const bl_view *v) { return v->port; }

int bl_view_watchers(const bl_view *v) { return atomic_load(&v->mb.watchers); }

unsigned long bl_view_frames(const bl_view *v) { return v->frames; }

/* Between runs nothing contends for long: wait for the lock rather than drop this one. */
void bl_view_snapshot(bl_view *v) {
  double wall = wall_now();
  for (int k = 0; k < 1000 && !publish(v, wall, thread_cpu()); k++)
    nanosleep(&(struct timespec){0, 1000000}, NULL);
}
