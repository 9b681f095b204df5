/* SPDX-License-Identifier: GPL-3.0-or-later */
/* memory.c: large arrays on huge pages. A large system's pair forces read their partners' rows
 * across the 25 particle arrays of megabytes each: with 4 kB pages every such access wants its
 * own entry of the TLB (2048 of them cover 8 MB, against 230 MB of particle arrays at 1e6
 * particles). Linux gives 2 MB pages to the ranges it is asked to (transparent huge pages in
 * "madvise" mode, as on Debian) or to all (mode "always"). Asked for the particles' block only
 * (particles.c): the list's arrays are streamed in order, and advising them too took the peak
 * memory at 1e6 particles from 392 to 406 B a particle (each array's last huge page partly
 * used), past the 400 B target, for no gain that could be told from the noise
 * (docs/benchmarks.md, thirteenth round). */
#define _DEFAULT_SOURCE /* madvise, MADV_HUGEPAGE */
#include "sim_internal.h"

#include <stdint.h>
#if defined(__linux__)
#include <sys/mman.h>
#endif

enum { HUGE_PAGE = 2 << 20, HUGE_MIN = 4 << 20 };

void bl_advise_huge(void *p, size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (!p || bytes < HUGE_MIN) return;
  const uintptr_t a = ((uintptr_t)p + HUGE_PAGE - 1) / HUGE_PAGE * HUGE_PAGE; /* whole pages */
  const uintptr_t b = ((uintptr_t)p + bytes) / HUGE_PAGE * HUGE_PAGE;
  if (b > a) (void)madvise((void *)a, b - a, MADV_HUGEPAGE); /* advice: a refusal changes nothing */
#else
  (void)p, (void)bytes;
#endif
}
