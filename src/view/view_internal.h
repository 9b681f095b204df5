/* SPDX-License-Identifier: GPL-3.0-or-later */
/* view_internal.h: inside the view ring, the frame text and the mailbox that hands the newest
 * frame from the simulation thread to the server's threads. */
#ifndef BL_VIEW_INTERNAL_H
#define BL_VIEW_INTERNAL_H

#include "bilayer_view.h"

#include <pthread.h>
#include <stdatomic.h>
#include <stddef.h>

/* A growable text buffer; failed is set (and the text cut) when memory runs out. */
typedef struct {
  char *text;
  size_t len, cap;
  int failed;
} bl_view_buf;
void bl_view_buf_reserve(bl_view_buf *b, size_t more);
void bl_view_buf_free(bl_view_buf *b);

/* Writes the simulation's state now as one server-sent event, "data: {json}\n\n" (docs/view.md
 * describes the fields); seq numbers the frame, wall is the monotonic clock in seconds. */
void bl_view_frame(bl_sim *sim, unsigned long seq, double wall, bl_view_buf *out);

/* The newest frame, shared: the simulation thread swaps a new one in when the lock is free
 * (it never waits), the streams copy it out under the lock. */
typedef struct {
  pthread_mutex_t lock;
  pthread_cond_t fresh;
  bl_view_buf front;
  unsigned long seq; /* 0: no frame yet */
  double making;     /* CPU seconds the simulation thread spent making the frames published */
  int closing;       /* the view ends: streams stop waiting */
  atomic_int watchers;
} bl_view_mailbox;

/* The HTTP server on 127.0.0.1 (view_server.c). */
typedef struct bl_view_server bl_view_server;
/* Listens on 127.0.0.1:*port (0: any free one, written back); NULL with err filled. */
bl_view_server *bl_view_server_start(bl_view_mailbox *mb, int *port, char *err, size_t errlen);
void bl_view_server_stop(bl_view_server *s);

/* The page, embedded at build time from src/view/page.html. */
extern const char bl_view_page[];
extern const size_t bl_view_page_size;

#endif
