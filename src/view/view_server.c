/* SPDX-License-Identifier: GPL-3.0-or-later */
/* view_server.c: the live view's HTTP server (libmicrohttpd, a thread per connection), bound to
 * 127.0.0.1 and view-only: GET of the page, of three.js from Debian's libjs-three, of the newest
 * frame, of the event stream of frames and of /status; anything else is refused before it
 * reaches a frame. */
#include "view_internal.h"

#include <arpa/inet.h>
#include <errno.h>
#include <fcntl.h>
#include <microhttpd.h>
#include <netinet/in.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#define MAX_WATCHERS 8       /* event streams at once; more get 503 */
#define MAX_CONNECTIONS 32   /* sockets at once, streams included */
#define REQUEST_MEMORY 16384 /* bytes per connection: longer request lines or headers get 431 */
#define MAX_URL 256          /* longer paths get 414 */
#define KEEPALIVE_SECONDS 1  /* a stream with no new frame sends a comment this often */

struct bl_view_server {
  struct MHD_Daemon *daemon;
  bl_view_mailbox *mb;
  int port;
  char host_ip[32], host_name[32]; /* the Host headers accepted: 127.0.0.1:port, localhost:port */
};

/* One browser's event stream: its own copy of the frame it is sending. */
typedef struct {
  bl_view_mailbox *mb;
  unsigned long seen;
  bl_view_buf frame;
  size_t sent;
} stream;

static enum MHD_Result answer(struct MHD_Connection *c, unsigned code, const char *type,
                              const char *text) {
  struct MHD_Response *r =
      MHD_create_response_from_buffer(strlen(text), (void *)text, MHD_RESPMEM_MUST_COPY);
  if (!r) return MHD_NO;
  MHD_add_response_header(r, "Content-Type", type);
  MHD_add_response_header(r, "Cache-Control", "no-store");
  MHD_add_response_header(r, "X-Content-Type-Options", "nosniff");
  MHD_add_response_header(
      r, "Content-Security-Policy",
      "default-src 'self'; script-src 'self' 'unsafe-inline'; style-src 'unsafe-inline'");
  enum MHD_Result ok = MHD_queue_response(c, code, r);
  MHD_destroy_response(r);
  return ok;
}

static enum MHD_Result refuse(struct MHD_Connection *c, unsigned code, const char *why) {
  return answer(c, code, "text/plain; charset=utf-8", why);
}

/* The newest frame, copied under the lock; waits up to the keepalive for one newer than seen.
 * Returns 1 with a new frame in s->frame, 0 on timeout, -1 when the view ends. */
static int take_frame(stream *s) {
  bl_view_mailbox *mb = s->mb;
  struct timespec until;
  clock_gettime(CLOCK_REALTIME, &until);
  until.tv_sec += KEEPALIVE_SECONDS;
  pthread_mutex_lock(&mb->lock);
  int rc = 0;
  while (!mb->closing && mb->seq == s->seen && rc == 0)
    rc = pthread_cond_timedwait(&mb->fresh, &mb->lock, &until);
  int got = mb->closing ? -1 : mb->seq != s->seen;
  if (got == 1) {
    s->frame.len = 0, s->frame.failed = 0;
    bl_view_buf_reserve(&s->frame, mb->front.len);
    if (!s->frame.failed) memcpy(s->frame.text, mb->front.text, mb->front.len);
    s->frame.len = s->frame.failed ? 0 : mb->front.len;
    s->seen = mb->seq, s->sent = 0;
  }
  pthread_mutex_unlock(&mb->lock);
  return got;
}

static ssize_t stream_read(void *cls, uint64_t pos, char *buf, size_t max) {
  (void)pos;
  stream *s = cls;
  if (s->sent == s->frame.len) {
    int got = take_frame(s);
    if (got < 0) return MHD_CONTENT_READER_END_OF_STREAM;
    if (got == 0) { /* a comment line: keeps the connection alive, finds closed ones */
      static const char keepalive[] = ":\n\n";
      size_t n = max < sizeof keepalive - 1 ? max : sizeof keepalive - 1;
      memcpy(buf, keepalive, n);
      return (ssize_t)n;
    }
  }
  size_t n = s->frame.len - s->sent < max ? s->frame.len - s->sent : max;
  memcpy(buf, s->frame.text + s->sent, n);
  s->sent += n;
  return (ssize_t)n;
}

/* The browser went away (or the view ends): it no longer counts as a watcher. */
static void stream_free(void *cls) {
  stream *s = cls;
  atomic_fetch_sub(&s->mb->watchers, 1);
  bl_view_buf_free(&s->frame);
  free(s);
}

static enum MHD_Result serve_events(struct MHD_Connection *c, bl_view_mailbox *mb) {
  if (atomic_fetch_add(&mb->watchers, 1) >= MAX_WATCHERS) {
    atomic_fetch_sub(&mb->watchers, 1);
    return refuse(c, MHD_HTTP_SERVICE_UNAVAILABLE, "too many watchers\n");
  }
  stream *s = calloc(1, sizeof *s);
  struct MHD_Response *r = s ? MHD_create_response_from_callback(MHD_SIZE_UNKNOWN, 64 * 1024,
                                                                 stream_read, s, stream_free)
                             : NULL;
  if (!r) {
    if (s) free(s);
    atomic_fetch_sub(&mb->watchers, 1);
    return MHD_NO;
  }
  s->mb = mb;
  MHD_add_response_header(r, "Content-Type", "text/event-stream");
  MHD_add_response_header(r, "Cache-Control", "no-store");
  enum MHD_Result ok = MHD_queue_response(c, MHD_HTTP_OK, r);
  MHD_destroy_response(r);
  return ok;
}

/* The newest frame as plain JSON (what a script or a test reads with one request). */
static enum MHD_Result serve_frame(struct MHD_Connection *c, bl_view_mailbox *mb) {
  stream s = {.mb = mb};
  pthread_mutex_lock(&mb->lock);
  int have = mb->seq > 0;
  static const char prefix[] = "data: ";
  if (have) {
    size_t n = mb->front.len - (sizeof prefix - 1) - 2; /* without "data: " and "\n\n" */
    bl_view_buf_reserve(&s.frame, n + 1);
    if (!s.frame.failed) memcpy(s.frame.text, mb->front.text + sizeof prefix - 1, n);
    s.frame.len = n;
  }
  pthread_mutex_unlock(&mb->lock);
  if (!have) return refuse(c, MHD_HTTP_SERVICE_UNAVAILABLE, "no frame yet\n");
  if (s.frame.failed) return MHD_NO;
  struct MHD_Response *r =
      MHD_create_response_from_buffer(s.frame.len, s.frame.text, MHD_RESPMEM_MUST_FREE);
  if (!r) return bl_view_buf_free(&s.frame), MHD_NO;
  MHD_add_response_header(r, "Content-Type", "application/json");
  MHD_add_response_header(r, "Cache-Control", "no-store");
  enum MHD_Result ok = MHD_queue_response(c, MHD_HTTP_OK, r);
  MHD_destroy_response(r);
  return ok;
}

/* The server's own state, for scripts and tests: event streams open now, frames made so far and
 * the CPU time the simulation thread spent making them. */
static enum MHD_Result serve_status(struct MHD_Connection *c, bl_view_mailbox *mb) {
  pthread_mutex_lock(&mb->lock);
  unsigned long seq = mb->seq;
  double making = mb->making;
  pthread_mutex_unlock(&mb->lock);
  char text[160];
  snprintf(text, sizeof text,
           "{\"watchers\":%d,\"frames\":%lu,\"making_seconds\":%.6f,\"max_watchers\":%d}\n",
           atomic_load(&mb->watchers), seq, making, MAX_WATCHERS);
  return answer(c, MHD_HTTP_OK, "application/json", text);
}

/* three.js is served from where Debian's libjs-three installs it (docs/view.md says why). */
static enum MHD_Result serve_file(struct MHD_Connection *c, const char *path) {
  int fd = open(path, O_RDONLY | O_CLOEXEC);
  struct stat st;
  if (fd < 0 || fstat(fd, &st) || !S_ISREG(st.st_mode)) {
    if (fd >= 0) close(fd);
    char why[512];
    snprintf(why, sizeof why, "%s is missing (apt-get install libjs-three)\n", path);
    return refuse(c, MHD_HTTP_NOT_FOUND, why);
  }
  struct MHD_Response *r = MHD_create_response_from_fd((uint64_t)st.st_size, fd);
  if (!r) return close(fd), MHD_NO;
  MHD_add_response_header(r, "Content-Type", "application/javascript");
  MHD_add_response_header(r, "X-Content-Type-Options", "nosniff");
  enum MHD_Result ok = MHD_queue_response(c, MHD_HTTP_OK, r);
  MHD_destroy_response(r);
  return ok;
}

/* A page of another site open in the same browser may send requests here, and a name it
 * controls may resolve to 127.0.0.1 (DNS rebinding): only requests addressed to this server by
 * its own name are answered. */
static int host_ok(const bl_view_server *s, struct MHD_Connection *c) {
  const char *host = MHD_lookup_connection_value(c, MHD_HEADER_KIND, MHD_HTTP_HEADER_HOST);
  return host && (!strcmp(host, s->host_ip) || !strcmp(host, s->host_name));
}

static int has_body(struct MHD_Connection *c) {
  const char *length = MHD_lookup_connection_value(c, MHD_HEADER_KIND, "Content-Length");
  return MHD_lookup_connection_value(c, MHD_HEADER_KIND, "Transfer-Encoding") ||
         (length && strcmp(length, "0"));
}

static enum MHD_Result route(void *cls, struct MHD_Connection *c, const char *url,
                             const char *method, const char *version, const char *upload,
                             size_t *upload_size, void **req) {
  (void)version, (void)upload;
  bl_view_server *s = cls;
  static int seen; /* the first call only announces the request; answer at the second */
  if (!*req) {     /* refused here, before a body is read */
    *req = &seen;
    if (strcmp(method, MHD_HTTP_METHOD_GET) && strcmp(method, MHD_HTTP_METHOD_HEAD))
      return refuse(c, MHD_HTTP_METHOD_NOT_ALLOWED, "the view is read-only: GET only\n");
    if (has_body(c)) return refuse(c, MHD_HTTP_BAD_REQUEST, "a GET carries no body\n");
    return MHD_YES;
  }
  if (*upload_size) return MHD_NO; /* a body has_body did not announce: drop the connection */
  if (!host_ok(s, c)) return refuse(c, MHD_HTTP_FORBIDDEN, "wrong Host\n");
  if (strlen(url) > MAX_URL) return refuse(c, MHD_HTTP_URI_TOO_LONG, "path too long\n");
  if (!strcmp(url, "/") || !strcmp(url, "/index.html"))
    return answer(c, MHD_HTTP_OK, "text/html; charset=utf-8", bl_view_page);
  if (!strcmp(url, "/events")) return serve_events(c, s->mb);
  if (!strcmp(url, "/frame")) return serve_frame(c, s->mb);
  if (!strcmp(url, "/status")) return serve_status(c, s->mb);
  if (!strcmp(url, "/three.min.js")) return serve_file(c, BL_THREE_DIR "/build/three.min.js");
  if (!strcmp(url, "/OrbitControls.js"))
    return serve_file(c, BL_THREE_DIR "/examples/js/controls/OrbitControls.js");
  return refuse(c, MHD_HTTP_NOT_FOUND, "not found\n");
}

/* The listening socket is ours, so that a port in use is named as such and port 0 can say
 * which port it got. */
static int listen_local(int *port, char *err, size_t errlen) {
  int fd = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return snprintf(err, errlen, "view: socket: %s", strerror(errno)), -1;
  int one = 1;
  setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  struct sockaddr_in a = {.sin_family = AF_INET, .sin_port = htons((uint16_t)*port)};
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof a;
  if (bind(fd, (struct sockaddr *)&a, sizeof a) || listen(fd, 16) ||
      getsockname(fd, (struct sockaddr *)&a, &len)) {
    snprintf(err, errlen, "view: cannot listen on 127.0.0.1:%d: %s%s", *port, strerror(errno),
             errno == EADDRINUSE ? " (another program has it: choose another port, or 0)" : "");
    close(fd);
    return -1;
  }
  *port = ntohs(a.sin_port);
  return fd;
}

bl_view_server *bl_view_server_start(bl_view_mailbox *mb, int *port, char *err, size_t errlen) {
  bl_view_server *s = calloc(1, sizeof *s);
  if (!s) return snprintf(err, errlen, "view: out of memory"), NULL;
  int fd = listen_local(port, err, errlen);
  if (fd < 0) return free(s), NULL;
  s->mb = mb, s->port = *port;
  snprintf(s->host_ip, sizeof s->host_ip, "127.0.0.1:%d", *port);
  snprintf(s->host_name, sizeof s->host_name, "localhost:%d", *port);
  /* The server's threads inherit a mask that blocks the signals meant for the program (Ctrl-C,
   * SIGTERM, readline's SIGWINCH...), so that they reach the main thread: the prompt's select()
   * and the run's interrupt. Faults (SIGSEGV...) stay with the thread that causes them. */
  sigset_t async, before;
  sigemptyset(&async);
  int blocked[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGCHLD, SIGWINCH, SIGALRM, SIGUSR1, SIGUSR2};
  for (size_t k = 0; k < sizeof blocked / sizeof *blocked; k++) sigaddset(&async, blocked[k]);
  pthread_sigmask(SIG_BLOCK, &async, &before);
  s->daemon = MHD_start_daemon(
      MHD_USE_THREAD_PER_CONNECTION | MHD_USE_INTERNAL_POLLING_THREAD | MHD_USE_POLL, 0, NULL, NULL,
      route, s, MHD_OPTION_LISTEN_SOCKET, fd, MHD_OPTION_CONNECTION_LIMIT,
      (unsigned)MAX_CONNECTIONS, MHD_OPTION_CONNECTION_MEMORY_LIMIT, (size_t)REQUEST_MEMORY,
      MHD_OPTION_CONNECTION_TIMEOUT, (unsigned)30, MHD_OPTION_END);
  pthread_sigmask(SIG_SETMASK, &before, NULL);
  if (!s->daemon) {
    snprintf(err, errlen, "view: the HTTP server did not start on 127.0.0.1:%d", *port);
    close(fd);
    free(s);
    return NULL;
  }
  return s;
}

void bl_view_server_stop(bl_view_server *s) {
  if (!s) return;
  MHD_stop_daemon(s->daemon); /* closes the listening socket too */
  free(s);
}
