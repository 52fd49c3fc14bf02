#pragma once

// The renderer's inner kernel: one bilinear sample of an RGBA8 image at a 24.8 fixed-point
// position, with 7-bit sub-pixel weights and exact integer sums. Two implementations with the
// same arithmetic: SSE2 (baseline x86-64, pmaddwd does two taps per instruction) and scalar.
// A test holds them bit-identical. ROSTO_X86_SIMD is the build's switch (CMake ROSTO_SIMD).

#include <cstdint>
#include <cstring>

#if defined(ROSTO_X86_SIMD)
#include <emmintrin.h>
#endif

namespace rosto::synth::detail {

// Writes R, G, B, A as value × 256 (8 fractional bits). `row0`/`row1` point at the two rows,
// x0/x1 are byte offsets of the two columns (x1 = x0 + 4 except at the right edge).
inline void bilinearScalar(const uint8_t* row0, const uint8_t* row1, int x0, int x1, uint32_t fx7,
                           uint32_t fy7, uint16_t* out) {
    for (int c = 0; c < 4; ++c) {
        const uint32_t top = row0[x0 + c] * (128 - fx7) + row0[x1 + c] * fx7;  // <= 32640
        const uint32_t bottom = row1[x0 + c] * (128 - fx7) + row1[x1 + c] * fx7;
        const uint32_t v = top * (128 - fy7) + bottom * fy7;  // value × 16384
        out[c] = static_cast<uint16_t>((v + 32) >> 6);
    }
}

#if defined(ROSTO_X86_SIMD)
inline void bilinearSse2(const uint8_t* row0, const uint8_t* row1, int x0, int x1, uint32_t fx7,
                         uint32_t fy7, uint16_t* out) {
    const auto load = [](const uint8_t* p) {
        int32_t v;
        std::memcpy(&v, p, 4);
        return _mm_cvtsi32_si128(v);
    };
    const __m128i zero = _mm_setzero_si128();
    // [c00 c01] pairs per channel as 16-bit lanes, times [(128 - fx), fx]
    const __m128i wx = _mm_set1_epi32(static_cast<int>((fx7 << 16) | (128 - fx7)));
    const __m128i top = _mm_madd_epi16(
        _mm_unpacklo_epi8(_mm_unpacklo_epi8(load(row0 + x0), load(row0 + x1)), zero), wx);
    const __m128i bottom = _mm_madd_epi16(
        _mm_unpacklo_epi8(_mm_unpacklo_epi8(load(row1 + x0), load(row1 + x1)), zero), wx);
    // [top bottom] pairs (each <= 32640, so signed 16-bit is exact), times [(128 - fy), fy]
    const __m128i packed = _mm_packs_epi32(top, bottom);
    const __m128i pairs = _mm_unpacklo_epi16(packed, _mm_srli_si128(packed, 8));
    const __m128i wy = _mm_set1_epi32(static_cast<int>((fy7 << 16) | (128 - fy7)));
    const __m128i v =
        _mm_srli_epi32(_mm_add_epi32(_mm_madd_epi16(pairs, wy), _mm_set1_epi32(32)), 6);
    // value × 256 <= 65280: pack to unsigned 16-bit without saturation (SSE2 has only signed packs)
    const __m128i biased = _mm_sub_epi32(v, _mm_set1_epi32(32768));
    const __m128i narrow = _mm_add_epi16(_mm_packs_epi32(biased, biased), _mm_set1_epi16(-32768));
    _mm_storel_epi64(reinterpret_cast<__m128i*>(out), narrow);
}
#endif

inline void bilinear(const uint8_t* row0, const uint8_t* row1, int x0, int x1, uint32_t fx7,
                     uint32_t fy7, uint16_t* out) {
#if defined(ROSTO_X86_SIMD)
    bilinearSse2(row0, row1, x0, x1, fx7, fy7, out);
#else
    bilinearScalar(row0, row1, x0, x1, fx7, fy7, out);
#endif
}

}  // namespace rosto::synth::detail
