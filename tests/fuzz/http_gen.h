/* SPDX-License-Identifier: GPL-3.0-or-later */
/* http_gen.h: bytes to requests sent to a live view (the view fuzzer's input language), and the
 * runner that sends them to one view kept open for the whole process. */
#ifndef BL_HTTP_GEN_H
#define BL_HTTP_GEN_H

#include <stddef.h>
#include <stdint.h>

/* The first byte chooses what frames the rest: bit 0 a valid request line (one of the view's
 * paths, by bit 4-5), bit 1 a valid Host header, bit 2 the blank line that ends the head, bit 3
 * a frame made before. The bytes go to the view over a socket as they are; the reply is read
 * and dropped. Then the view must still answer GET /status, else the runner aborts (a finding).
 * Returns 0. */
int bl_http_run(const uint8_t *data, size_t size);

#endif
