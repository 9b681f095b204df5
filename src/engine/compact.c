/* SPDX-License-Identifier: GPL-3.0-or-later */
/* compact.c: the indices of the set flags of a byte array, in order, without a branch a flag:
 * the candidate test's pairs (pair_kernel.c) and the particles on the plate (contact.c). */
#include "sim_internal.h"

#include <string.h>
#if defined(__AVX2__)
#include <immintrin.h>

/* Where the set bits of a byte are: pack[m][q] is the position of the q-th set bit of m. */
static unsigned char pack[256][8];
__attribute__((constructor)) static void pack_init(void) {
  for (int m = 0; m < 256; m++)
    for (int b = 0, q = 0; b < 8; b++)
      if (m >> b & 1) pack[m][q++] = (unsigned char)b;
}
#endif

/* (sim_internal.h) Where flags lies in the last len bytes of out's 4 len (the candidate test's
 * layout), each flag is read before an entry may cover it. With AVX2, eight flags at a time:
 * their mask, the positions of its set bits from a table, eight entries stored at once (those
 * past the count are overwritten next; the 32 bytes stored at out[n], n <= e, end before the
 * flags of the next eight while e + 8 <= len), where the plain loop takes seven instructions a
 * flag (247 instead of 260 instructions per particle-step on the baseline). (The entries are below 2^32: the
 * list's indices are 32-bit; the vector adds wrap alike.) */
size_t bl_compact_flags(uint32_t *out, const unsigned char *flags, size_t k0, size_t len) {
  size_t n = 0, e = 0;
#if defined(__AVX2__)
  for (; e + 8 <= len; e += 8) {
    long long w;
    memcpy(&w, flags + e, 8);
    const __m128i zero = _mm_cmpeq_epi8(_mm_cvtsi64_si128(w), _mm_setzero_si128());
    const unsigned m = ~(unsigned)_mm_movemask_epi8(zero) & 0xffu;
    const __m128i at = _mm_loadl_epi64((const __m128i *)pack[m]);
    const __m256i k = _mm256_add_epi32(_mm256_cvtepu8_epi32(at), _mm256_set1_epi32((int)(k0 + e)));
    _mm256_storeu_si256((__m256i *)(out + n), k);
    n += (size_t)__builtin_popcount(m);
  }
#endif
  for (; e < len; e++) {
    const unsigned char f = flags[e]; /* (read before out[n], n <= e, may cover it) */
    out[n] = (uint32_t)(k0 + e), n += f != 0;
  }
  return n;
}
