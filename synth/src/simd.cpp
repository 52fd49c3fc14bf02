#include "rosto/synth/simd.hpp"

namespace rosto::synth {

bool simdSupported(Simd simd) {
    switch (simd) {
        case Simd::Scalar:
            return true;
        case Simd::Sse2:
#if defined(ROSTO_X86_SIMD)
            return true;  // part of x86-64
#else
            return false;
#endif
        case Simd::Avx2:
#if defined(ROSTO_X86_SIMD)
            return __builtin_cpu_supports("avx2");
#else
            return false;
#endif
    }
    return false;
}

Simd bestSimd() {
    static const Simd best = simdSupported(Simd::Avx2)   ? Simd::Avx2
                             : simdSupported(Simd::Sse2) ? Simd::Sse2
                                                         : Simd::Scalar;
    return best;
}

const char* simdName(Simd simd) {
    switch (simd) {
        case Simd::Scalar:
            return "scalar";
        case Simd::Sse2:
            return "sse2";
        case Simd::Avx2:
            return "avx2";
    }
    return "?";
}

}  // namespace rosto::synth
