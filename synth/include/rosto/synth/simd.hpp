#pragma once

// The renderer's instruction-set paths. Every path does the same integer and IEEE arithmetic in
// the same order, so they give bit-identical frames (tested); the widest the CPU offers is chosen
// at run time.

namespace rosto::synth {

enum class Simd {
    Scalar,  // plain C++: any CPU, and the only path of a build without SIMD (ROSTO_SIMD=OFF)
    Sse2,    // the x86-64 baseline
    Avx2,    // chosen at run time where the CPU has it
};

// Whether this build has the path and this CPU can run it.
bool simdSupported(Simd simd);

// The widest supported path.
Simd bestSimd();

const char* simdName(Simd simd);

}  // namespace rosto::synth
