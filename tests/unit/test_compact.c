/* SPDX-License-Identifier: GPL-3.0-or-later */
/* test_compact.c: the candidate test's compaction (bl_compact_flags, compact.c; eight flags
 * at a time with AVX2, one at a time without) gives the entries of the nonzero flags in order,
 * as the plain loop does: for every length from 0 to 80, random flags of every density and
 * touch-state values, at an offset k0, with the flags where the candidate test keeps them (in
 * the last len bytes of the output's own storage) and apart; nothing written beyond the output. */
#include "sim_internal.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int main(void) {
  int fails = 0;
  unsigned seed = 12345;
  size_t cases = 0;
  for (size_t len = 0; len <= 80; len++)
    for (int density = 0; density <= 8; density++)
      for (int trial = 0; trial < 20; trial++) {
        unsigned char flags[80];
        for (size_t e = 0; e < len; e++) {
          seed = seed * 1103515245u + 12345u;
          const int set = (int)((seed >> 16) % 8) < density;
          flags[e] = set ? (unsigned char)(1 + (seed >> 8) % 19) : 0; /* (touch states too) */
        }
        const size_t k0 = 1000 + 37 * len;
        uint32_t want[80];
        size_t nwant = 0;
        for (size_t e = 0; e < len; e++)
          if (flags[e]) want[nwant++] = (uint32_t)(k0 + e);
        /* apart: an output with a guard word after it */
        uint32_t apart[81];
        apart[len] = 0xdeadbeef;
        const size_t na = bl_compact_flags(apart, flags, k0, len);
        /* in place: the flags in the last len bytes of the output */
        uint32_t inplace[81];
        inplace[len] = 0xfeedface;
        unsigned char *tail = (unsigned char *)(inplace + len) - len;
        memcpy(tail, flags, len);
        const size_t ni = bl_compact_flags(inplace, tail, k0, len);
        const int ok = na == nwant && ni == nwant && !memcmp(apart, want, nwant * 4) &&
                       !memcmp(inplace, want, nwant * 4) && apart[len] == 0xdeadbeef &&
                       inplace[len] == 0xfeedface;
        if (!ok && fails++ < 5)
          printf("length %zu, density %d/8: %zu and %zu entries of %zu: FAILED\n", len, density, na,
                 ni, nwant);
        cases++;
      }
  printf("%zu flag patterns, lengths 0 to 80: the plain loop's entries%s\n", cases,
         fails ? ": FAILED" : ": ok");
  return fails != 0;
}
