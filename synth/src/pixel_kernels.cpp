#include "rosto/synth/detail/pixel_kernels.hpp"

#include <algorithm>
#include <cstddef>
#include <cstring>

#include "rosto/synth/detail/bilinear.hpp"

#if defined(ROSTO_X86_SIMD)
#include <immintrin.h>
#endif

namespace rosto::synth::detail {

namespace {

// One sample at 24.11 fixed point (the cell's linear step keeps 3 more fractional bits).
template <bool UseSse2>
inline void samplePixel(const WarpSource& s, int32_t sx11, int32_t sy11, uint16_t* out) {
    const int32_t maxX = (s.width - 1) << 8;
    const int32_t maxY = (s.height - 1) << 8;
    const int32_t sx = std::clamp(sx11 >> kWarpCellShift, 0, maxX);
    const int32_t sy = std::clamp(sy11 >> kWarpCellShift, 0, maxY);
    const ptrdiff_t stride = static_cast<ptrdiff_t>(s.width) * 4;
    const uint8_t* row0 = s.pixels + (sy >> 8) * stride;
    const uint8_t* row1 = sy < maxY ? row0 + stride : row0;
    const int x0 = (sx >> 8) * 4;
    const int x1 = sx < maxX ? x0 + 4 : x0;
    const auto fx7 = static_cast<uint32_t>(sx & 255) >> 1;
    const auto fy7 = static_cast<uint32_t>(sy & 255) >> 1;
#if defined(ROSTO_X86_SIMD)
    if constexpr (UseSse2) {
        bilinearSse2(row0, row1, x0, x1, fx7, fy7, out);
        return;
    }
#endif
    bilinearScalar(row0, row1, x0, x1, fx7, fy7, out);
}

// A sample dissolved over what is under it, blend/256 of the sample.
inline uint16_t dissolve(uint32_t under, uint32_t sample, uint32_t blend) {
    return static_cast<uint16_t>((under * (256 - blend) + sample * blend + 128) >> 8);
}

// The dissolve's weight at one pixel (Dissolve in pixel_kernels.hpp): sharper inside the opening.
inline uint32_t pixelBlend(uint32_t underA, uint32_t sampleA, const Dissolve& over) {
    if (underA + sampleA == 2 * 65280) {
        return over.blend;  // both outside any opening (A ≤ 65280): what the formula gives, sooner
    }
    const uint32_t o =
        ((65280 - underA) * (256 - over.blend) + (65280 - sampleA) * over.blend + 128) >> 8;
    return static_cast<uint32_t>(static_cast<int32_t>(over.blend) +
                                 ((over.sharpen * static_cast<int32_t>(o >> 8) + 128) >> 8));
}

// Pixels [begin, end) one at a time; they all lie in cells whose nodes are given.
template <bool UseSse2>
void warpPixels(const WarpSource& s, const int32_t* nodeX, const int32_t* nodeY, int begin, int end,
                uint16_t* out, const Dissolve& over) {
    for (int x = begin; x < end;) {
        // Within one cell the position is linear in x: step it by a constant.
        const int g = x >> kWarpCellShift;
        const int cellEnd = std::min(end, (g + 1) << kWarpCellShift);
        const int32_t fx = x & (kWarpCell - 1);
        const int32_t dx = nodeX[g + 1] - nodeX[g];
        const int32_t dy = nodeY[g + 1] - nodeY[g];
        int32_t sx11 = nodeX[g] * kWarpCell + dx * fx;
        int32_t sy11 = nodeY[g] * kWarpCell + dy * fx;
        for (; x < cellEnd; ++x, sx11 += dx, sy11 += dy) {
            const size_t at = static_cast<size_t>(x) * 4;
            if (over.under == nullptr) {
                samplePixel<UseSse2>(s, sx11, sy11, out + at);
                continue;
            }
            uint16_t sample[4];
            samplePixel<UseSse2>(s, sx11, sy11, sample);
            const uint32_t blend = pixelBlend(over.under[at + 3], sample[3], over);
            for (size_t c = 0; c < 4; ++c) {
                out[at + c] = dissolve(over.under[at + c], sample[c], blend);
            }
        }
    }
}

#if defined(ROSTO_X86_SIMD)
// The pixel pairs (p, p + 1) at the four byte offsets `offsets[0..3]`, in pixel order:
// [p0 pair, p1 pair | p2 pair, p3 pair].
[[gnu::target("avx2"), gnu::always_inline]] inline __m256i loadPairsAvx2(const uint8_t* bytes,
                                                                         const int32_t* offsets) {
    // Plain 64-bit loads: faster than vpgatherdq here.
    const auto pair = [bytes, offsets](int i) {
        long long p;
        long long q;
        std::memcpy(&p, bytes + offsets[i], 8);
        std::memcpy(&q, bytes + offsets[i + 1], 8);
        return _mm_set_epi64x(q, p);
    };
    return _mm256_setr_m128i(pair(0), pair(2));
}

// The horizontal taps of four pixels: l·(128 − fx) + r·fx per channel, less 128·128, as signed
// 16-bit in the pixels' RGBA order. pmaddubsw multiplies unsigned weights (0-128) by signed
// bytes, so the pixels are taken less 128: both products together stay within ±16384, exact.
[[gnu::target("avx2"), gnu::always_inline]] inline __m256i horizontalAvx2(__m256i pairs,
                                                                          __m256i wx) {
    // [l r] of each channel side by side: lR rR lG rG lB rB lA rA
    const __m256i interleave =
        _mm256_setr_epi8(0, 4, 1, 5, 2, 6, 3, 7, 8, 12, 9, 13, 10, 14, 11, 15, 0, 4, 1, 5, 2, 6, 3,
                         7, 8, 12, 9, 13, 10, 14, 11, 15);
    const __m256i centred =
        _mm256_xor_si256(_mm256_shuffle_epi8(pairs, interleave), _mm256_set1_epi8(-128));
    return _mm256_maddubs_epi16(wx, centred);
}

// The vertical taps of four pixels from their horizontal ones (horizontalAvx2's, less 128·128),
// with each pixel's [(128 − fy), fy] 16-bit pair in the dwords of `low` (pixels 0 and 2) and
// `high` (1 and 3): value × 256 per channel, the pixels' RGBA order.
[[gnu::target("avx2"), gnu::always_inline]] inline __m256i verticalAvx2(__m256i top, __m256i bottom,
                                                                        __m256i low, __m256i high) {
    // the bias (128·128 · (128 − fy + fy)) back, and the scalar twin's rounding
    const __m256i offset = _mm256_set1_epi32(128 * 128 * 128 + 32);
    const __m256i v0 = _mm256_srli_epi32(
        _mm256_add_epi32(_mm256_madd_epi16(_mm256_unpacklo_epi16(top, bottom), low), offset), 6);
    const __m256i v1 = _mm256_srli_epi32(
        _mm256_add_epi32(_mm256_madd_epi16(_mm256_unpackhi_epi16(top, bottom), high), offset), 6);
    return _mm256_packus_epi32(v0, v1);  // <= 65280; within 128-bit lanes: the order is kept
}

// dissolve() on sixteen values: (u − 32768) and (s − 32768) fit signed 16-bit, so one pmaddwd
// gives u·keep + s·blend − 32768·256 exactly. The [keep, blend] pairs of the first pixel of each
// 128-bit lane (its four channels) in `first`, of the second in `second`.
[[gnu::target("avx2"), gnu::always_inline]] inline __m256i dissolveAvx2(const uint16_t* under,
                                                                        __m256i sample,
                                                                        __m256i first,
                                                                        __m256i second) {
    const __m256i bias = _mm256_set1_epi16(-32768);
    const __m256i u =
        _mm256_xor_si256(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(under)), bias);
    const __m256i v = _mm256_xor_si256(sample, bias);
    const __m256i offset = _mm256_set1_epi32(32768 * 256 + 128);
    const __m256i low = _mm256_srli_epi32(
        _mm256_add_epi32(_mm256_madd_epi16(_mm256_unpacklo_epi16(u, v), first), offset), 8);
    const __m256i high = _mm256_srli_epi32(
        _mm256_add_epi32(_mm256_madd_epi16(_mm256_unpackhi_epi16(u, v), second), offset), 8);
    return _mm256_packus_epi32(low, high);  // both within 128-bit lanes: the order is kept
}

// dissolveAvx2 with each pixel's own weight (pixelBlend): four pixels, their A in the top 16 bits
// of each 64-bit lane.
[[gnu::target("avx2"), gnu::always_inline]] inline __m256i dissolvePerPixelAvx2(
    const uint16_t* under, __m256i sample, const Dissolve& over) {
    const __m256i u = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(under));
    const __m256i full = _mm256_set1_epi64x(65280);
    // 65280 − A in the low 32 bits of each 64-bit lane, 0 in the high ones
    const __m256i o0 = _mm256_sub_epi64(full, _mm256_srli_epi64(u, 48));
    const __m256i o1 = _mm256_sub_epi64(full, _mm256_srli_epi64(sample, 48));
    const __m256i o = _mm256_srli_epi32(
        _mm256_add_epi32(
            _mm256_add_epi32(
                _mm256_mullo_epi32(o0, _mm256_set1_epi32(static_cast<int>(256 - over.blend))),
                _mm256_mullo_epi32(o1, _mm256_set1_epi32(static_cast<int>(over.blend)))),
            _mm256_set1_epi32(128)),
        8);
    const __m256i t = _mm256_add_epi32(
        _mm256_set1_epi32(static_cast<int>(over.blend)),
        _mm256_srai_epi32(_mm256_add_epi32(_mm256_mullo_epi32(_mm256_srli_epi32(o, 8),
                                                              _mm256_set1_epi32(over.sharpen)),
                                           _mm256_set1_epi32(128)),
                          8));
    // [256 − t, t] as 16-bit pairs; dword 0 of each 128-bit lane is its first pixel's, dword 2
    // its second's
    const __m256i w =
        _mm256_or_si256(_mm256_sub_epi32(_mm256_set1_epi32(256), t), _mm256_slli_epi32(t, 16));
    return dissolveAvx2(under, sample, _mm256_shuffle_epi32(w, 0x00),
                        _mm256_shuffle_epi32(w, 0xAA));
}

// Whether all eight pixels at `a` and `b` (four each) are opaque: outside every opening.
[[gnu::target("avx2"), gnu::always_inline]] inline bool opaqueAvx2(__m256i a, __m256i b) {
    const __m256i full = _mm256_set1_epi16(static_cast<int16_t>(65280));
    const int mask = _mm256_movemask_epi8(
        _mm256_and_si256(_mm256_cmpeq_epi16(a, full), _mm256_cmpeq_epi16(b, full)));
    constexpr auto kAlphaBytes = static_cast<int>(0xC0C0C0C0u);
    return (mask & kAlphaBytes) == kAlphaBytes;
}

// Eight pixels at once, one whole cell: the tap pairs read, then bilinearScalar's sums, the
// horizontal ones by pmaddubsw on bytes (all four channels of a pixel in one 64-bit lane, no
// unpacking into channels), the vertical ones by pmaddwd.
[[gnu::target("avx2")]] void warpCellsAvx2(const WarpSource& s, const int32_t* nodeX,
                                           const int32_t* nodeY, int firstCell, int cells,
                                           uint16_t* out, const Dissolve& over) {
    const __m256i weights =
        _mm256_set1_epi32(static_cast<int>((over.blend << 16) | (256 - over.blend)));
    const __m256i steps = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
    const __m256i zero = _mm256_setzero_si256();
    const __m256i maxX = _mm256_set1_epi32((s.width - 1) << 8);
    const __m256i maxY = _mm256_set1_epi32((s.height - 1) << 8);
    const __m256i stride = _mm256_set1_epi32(s.width * 4);
    const __m256i four = _mm256_set1_epi32(4);
    const __m256i fraction = _mm256_set1_epi32(255);
    const __m256i full = _mm256_set1_epi32(128);
    const __m256i swapped = _mm256_set1_epi32(128 << 8);
    // each of pixels 0-3 (4-7) in both dwords of its 64-bit lane
    const __m256i pixels0 = _mm256_setr_epi32(0, 0, 1, 1, 2, 2, 3, 3);
    const __m256i pixels1 = _mm256_setr_epi32(4, 4, 5, 5, 6, 6, 7, 7);
    for (int g = firstCell; g < firstCell + cells; ++g) {
        const __m256i sx11 =
            _mm256_add_epi32(_mm256_set1_epi32(nodeX[g] * kWarpCell),
                             _mm256_mullo_epi32(_mm256_set1_epi32(nodeX[g + 1] - nodeX[g]), steps));
        const __m256i sy11 =
            _mm256_add_epi32(_mm256_set1_epi32(nodeY[g] * kWarpCell),
                             _mm256_mullo_epi32(_mm256_set1_epi32(nodeY[g + 1] - nodeY[g]), steps));
        const __m256i sx =
            _mm256_min_epi32(_mm256_max_epi32(_mm256_srai_epi32(sx11, kWarpCellShift), zero), maxX);
        const __m256i sy =
            _mm256_min_epi32(_mm256_max_epi32(_mm256_srai_epi32(sy11, kWarpCellShift), zero), maxY);
        const __m256i at00 = _mm256_add_epi32(_mm256_mullo_epi32(_mm256_srli_epi32(sy, 8), stride),
                                              _mm256_slli_epi32(_mm256_srli_epi32(sx, 8), 2));
        // Each tap pair is one 64-bit read. At the last column (fx = 0 there: the pixel alone, as
        // in the scalar twin) the pair is read one pixel to the left with the weights swapped,
        // so no read leaves the image; at the last row the lower pair is the upper one.
        const __m256i inside = _mm256_cmpgt_epi32(maxX, sx);
        const __m256i pairAt = _mm256_sub_epi32(at00, _mm256_andnot_si256(inside, four));
        const __m256i down = _mm256_and_si256(_mm256_cmpgt_epi32(maxY, sy), stride);
        alignas(32) int32_t upper[8];
        alignas(32) int32_t lower[8];
        _mm256_store_si256(reinterpret_cast<__m256i*>(upper), pairAt);
        _mm256_store_si256(reinterpret_cast<__m256i*>(lower), _mm256_add_epi32(pairAt, down));
        // Read back from memory: left to itself the compiler takes them out of the registers with
        // vpextrd, two micro-ops each, which is slower.
        asm("" : : "r"(upper), "r"(lower) : "memory");
        const __m256i fx = _mm256_srli_epi32(_mm256_and_si256(sx, fraction), 1);
        const __m256i fy = _mm256_srli_epi32(_mm256_and_si256(sy, fraction), 1);
        // [(128 − fx), fx] as bytes, twice in each dword; at the last column [0, 128]
        const __m256i wx16 = _mm256_blendv_epi8(
            swapped, _mm256_or_si256(_mm256_sub_epi32(full, fx), _mm256_slli_epi32(fx, 8)), inside);
        const __m256i wx = _mm256_or_si256(wx16, _mm256_slli_epi32(wx16, 16));
        const __m256i wy = _mm256_or_si256(_mm256_sub_epi32(full, fy), _mm256_slli_epi32(fy, 16));
        const __m256i wx0 = _mm256_permutevar8x32_epi32(wx, pixels0);
        const __m256i wx1 = _mm256_permutevar8x32_epi32(wx, pixels1);
        const __m256i wy0 = _mm256_permutevar8x32_epi32(wy, pixels0);
        const __m256i wy1 = _mm256_permutevar8x32_epi32(wy, pixels1);
        __m256i first =
            verticalAvx2(horizontalAvx2(loadPairsAvx2(s.pixels, upper), wx0),
                         horizontalAvx2(loadPairsAvx2(s.pixels, lower), wx0),
                         _mm256_shuffle_epi32(wy0, 0x00), _mm256_shuffle_epi32(wy0, 0xAA));
        __m256i second =
            verticalAvx2(horizontalAvx2(loadPairsAvx2(s.pixels, upper + 4), wx1),
                         horizontalAvx2(loadPairsAvx2(s.pixels, lower + 4), wx1),
                         _mm256_shuffle_epi32(wy1, 0x00), _mm256_shuffle_epi32(wy1, 0xAA));
        const size_t at = static_cast<size_t>(g) * kWarpCell * 4;
        if (over.under != nullptr) {
            const uint16_t* under = over.under + at;
            if (over.sharpen == 0 ||
                (opaqueAvx2(first, second) &&
                 opaqueAvx2(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(under)),
                            _mm256_loadu_si256(reinterpret_cast<const __m256i*>(under + 16))))) {
                first = dissolveAvx2(under, first, weights, weights);
                second = dissolveAvx2(under + 16, second, weights, weights);
            } else {
                first = dissolvePerPixelAvx2(under, first, over);
                second = dissolvePerPixelAvx2(under + 16, second, over);
            }
        }
        _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + at), first);
        _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + at + 16), second);
    }
}
#endif

// The uniform loops, written for the compiler to vectorise, instantiated once per instruction set.
[[gnu::always_inline]] inline void compositeBody(const uint16_t* __restrict mouth,
                                                 const uint8_t* __restrict alpha, size_t begin,
                                                 size_t end, uint8_t* __restrict dst) {
    for (size_t i = begin; i < end; ++i) {
        const uint32_t a = alpha[i];
        dst[i] = static_cast<uint8_t>((mouth[i] * a + dst[i] * 256u * (255 - a) + 255 * 128) /
                                      (255 * 256));
    }
}

[[gnu::always_inline]] inline void mouthBytesBody(const uint16_t* __restrict mouth,
                                                  const uint8_t* __restrict alpha, size_t n,
                                                  uint8_t* __restrict dst) {
    for (size_t p = 0; p < n; ++p) {
        for (size_t c = 0; c < 3; ++c) {
            dst[p * 4 + c] = static_cast<uint8_t>((mouth[p * 4 + c] + 128) >> 8);
        }
        dst[p * 4 + 3] = alpha[p];
    }
}

[[gnu::always_inline]] inline void sampleBytesBody(const uint16_t* __restrict samples, size_t n,
                                                   uint8_t* __restrict dst) {
    for (size_t i = 0; i < n * 4; ++i) {
        dst[i] = static_cast<uint8_t>((samples[i] + 128) >> 8);
    }
}

void sampleBytesPortable(const uint16_t* samples, size_t n, uint8_t* dst) {
    sampleBytesBody(samples, n, dst);
}

void mouthBytesPortable(const uint16_t* mouth, const uint8_t* alpha, size_t n, uint8_t* dst) {
    mouthBytesBody(mouth, alpha, n, dst);
}

void compositePortable(const uint16_t* mouth, const uint8_t* alpha, size_t begin, size_t end,
                       uint8_t* dst) {
    compositeBody(mouth, alpha, begin, end, dst);
}

#if defined(ROSTO_X86_SIMD)
// Eight pixels' R, G, B, A (× 256) narrowed to bytes with rounding, in pixel order.
[[gnu::target("avx2"), gnu::always_inline]] inline __m256i narrowEightAvx2(const uint16_t* values) {
    const __m256i round = _mm256_set1_epi16(128);
    const auto* src = reinterpret_cast<const __m256i*>(values);
    const __m256i lo = _mm256_srli_epi16(_mm256_add_epi16(_mm256_loadu_si256(src), round), 8);
    const __m256i hi = _mm256_srli_epi16(_mm256_add_epi16(_mm256_loadu_si256(src + 1), round), 8);
    // packus works within 128-bit lanes: pixels 0 1 4 5 2 3 6 7 → 0-7
    return _mm256_permute4x64_epi64(_mm256_packus_epi16(lo, hi), 0xd8);
}

// Eight pixels at a time: narrow R, G, B, A with rounding, then put the mask's α in A.
[[gnu::target("avx2")]] void mouthBytesAvx2(const uint16_t* mouth, const uint8_t* alpha, size_t n,
                                            uint8_t* dst) {
    const __m256i rgb = _mm256_set1_epi32(0x00ffffff);
    size_t p = 0;
    for (; p + 8 <= n; p += 8) {
        const __m256i bytes = narrowEightAvx2(mouth + p * 4);
        int64_t a8;
        std::memcpy(&a8, alpha + p, 8);
        const __m256i a = _mm256_slli_epi32(_mm256_cvtepu8_epi32(_mm_cvtsi64_si128(a8)), 24);
        _mm256_storeu_si256(reinterpret_cast<__m256i*>(dst + p * 4),
                            _mm256_or_si256(_mm256_and_si256(bytes, rgb), a));
    }
    mouthBytesBody(mouth + p * 4, alpha + p, n - p, dst + p * 4);
}

[[gnu::target("avx2")]] void sampleBytesAvx2(const uint16_t* samples, size_t n, uint8_t* dst) {
    size_t p = 0;
    for (; p + 8 <= n; p += 8) {
        _mm256_storeu_si256(reinterpret_cast<__m256i*>(dst + p * 4),
                            narrowEightAvx2(samples + p * 4));
    }
    sampleBytesBody(samples + p * 4, n - p, dst + p * 4);
}

[[gnu::target("avx2")]] void compositeAvx2(const uint16_t* mouth, const uint8_t* alpha,
                                           size_t begin, size_t end, uint8_t* dst) {
    compositeBody(mouth, alpha, begin, end, dst);
}
#endif

}  // namespace

void mouthBytes(Simd simd, const uint16_t* mouth, const uint8_t* alpha, size_t n, uint8_t* dst) {
#if defined(ROSTO_X86_SIMD)
    if (simd == Simd::Avx2) {
        mouthBytesAvx2(mouth, alpha, n, dst);
        return;
    }
#endif
    (void)simd;
    mouthBytesPortable(mouth, alpha, n, dst);
}

void sampleBytes(Simd simd, const uint16_t* samples, size_t n, uint8_t* dst) {
#if defined(ROSTO_X86_SIMD)
    if (simd == Simd::Avx2) {
        sampleBytesAvx2(samples, n, dst);
        return;
    }
#endif
    (void)simd;
    sampleBytesPortable(samples, n, dst);
}

void compositeRow(Simd simd, const uint16_t* mouth, const uint8_t* alpha, size_t begin, size_t end,
                  uint8_t* dst) {
#if defined(ROSTO_X86_SIMD)
    if (simd == Simd::Avx2) {
        compositeAvx2(mouth, alpha, begin, end, dst);
        return;
    }
#endif
    (void)simd;
    compositePortable(mouth, alpha, begin, end, dst);
}

void warpRow(Simd simd, const WarpSource& source, const int32_t* nodeX, const int32_t* nodeY,
             int begin, int end, uint16_t* out, const Dissolve& over) {
    if (begin >= end) {
        return;
    }
#if defined(ROSTO_X86_SIMD)
    if (simd == Simd::Avx2 && source.width >= 2) {
        // the partial cells at both ends one pixel at a time, the whole cells eight at a time
        const int firstCell = (begin + kWarpCell - 1) >> kWarpCellShift;
        const int lastCell = end >> kWarpCellShift;  // one past the last whole cell
        if (firstCell < lastCell) {
            warpPixels<true>(source, nodeX, nodeY, begin, firstCell << kWarpCellShift, out, over);
            warpCellsAvx2(source, nodeX, nodeY, firstCell, lastCell - firstCell, out, over);
            warpPixels<true>(source, nodeX, nodeY, lastCell << kWarpCellShift, end, out, over);
            return;
        }
        simd = Simd::Sse2;
    }
    if (simd == Simd::Sse2) {
        warpPixels<true>(source, nodeX, nodeY, begin, end, out, over);
        return;
    }
#endif
    (void)simd;
    warpPixels<false>(source, nodeX, nodeY, begin, end, out, over);
}

}  // namespace rosto::synth::detail
