/* SPDX-License-Identifier: GPL-3.0-or-later */
/* http_gen.c: the view fuzzer's input language and runner (http_gen.h): a small simulation with
 * a live view on a free port, opened once; each input is one connection's bytes. */
#include "http_gen.h"

#include "bilayer_view.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

static bl_view *view;
static int port;

/* Eight particles on a plate: enough for a frame with every field. */
static void open_view(void) {
  bl_sim *sim;
  char err[256];
  bl_config cfg = {.lx = 0.02, .ly = 0.02, .dt = 1e-5, .gravity = 9.81, .seed = 1};
  if (bl_sim_new(&cfg, &sim, err, sizeof err) != BL_OK) fprintf(stderr, "%s\n", err), abort();
  int s;
  bl_species_add(sim, "grain \"x\"\n", 1e-5, 1e-3, &s); /* a name that JSON must escape */
  for (int i = 0; i < 8; i++) {
    double r[3] = {0.002 + 0.0024 * i, 0.01, 0.002}, v[3] = {0.1 * i, 0, 0};
    bl_particle_add(sim, s, r, v, NULL);
  }
  bl_particle_glue(sim, 3, 1);
  if (bl_view_open(sim, 0, 60, &view) != BL_OK) fprintf(stderr, "%s\n", bl_sim_error(sim)), abort();
  port = bl_view_port(view);
}

/* Sends n bytes on a fresh connection, reads what comes back until a pause of wait_us; returns
 * the first bytes of the reply in head (NUL-terminated). */
static void exchange(const void *bytes, size_t n, char *head, size_t cap, long wait_us) {
  int fd = socket(AF_INET, SOCK_STREAM, 0);
  struct sockaddr_in a = {.sin_family = AF_INET, .sin_port = htons((uint16_t)port)};
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  struct timeval tv = {wait_us / 1000000, wait_us % 1000000};
  setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &tv, sizeof tv);
  head[0] = 0;
  if (connect(fd, (struct sockaddr *)&a, sizeof a)) {
    close(fd);
    return;
  }
  send(fd, bytes, n, MSG_NOSIGNAL);
  shutdown(fd, SHUT_WR); /* the request is complete: the server answers, then closes */
  char buf[65536];
  size_t got = 0;
  for (ssize_t k; got < 1 << 20 && (k = recv(fd, buf, sizeof buf, 0)) > 0; got += (size_t)k)
    if (got == 0) snprintf(head, cap, "%.*s", (int)k, buf);
  close(fd);
}

static const char *const paths[] = {"/", "/events", "/frame", "/status"};

int bl_http_run(const uint8_t *data, size_t size) {
  if (!view) open_view();
  if (size == 0) return 0;
  unsigned mode = data[0];
  static char request[1 << 17];
  size_t n = 0, body = size - 1 < 65536 ? size - 1 : 65536;
  if (mode & 1) n += (size_t)snprintf(request, 256, "GET %s HTTP/1.1\r\n", paths[(mode >> 4) & 3]);
  if (mode & 2) n += (size_t)snprintf(request + n, 256, "Host: 127.0.0.1:%d\r\n", port);
  memcpy(request + n, data + 1, body), n += body;
  if (mode & 4) memcpy(request + n, "\r\n\r\n", 4), n += 4;
  if (mode & 8) bl_view_snapshot(view);
  char head[64];
  exchange(request, n, head, sizeof head, 100000); /* an event stream never ends by itself */
  char status[128];
  int len =
      snprintf(status, sizeof status, "GET /status HTTP/1.1\r\nHost: 127.0.0.1:%d\r\n\r\n", port);
  exchange(status, (size_t)len, head, sizeof head, 5000000); /* a busy machine is no finding */
  if (strncmp(head, "HTTP/1.1 200", 12))
    fprintf(stderr, "the view stopped answering: '%s'\n", head), abort();
  return 0;
}
