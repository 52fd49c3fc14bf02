#pragma once

// Shared by the libFuzzer harnesses: a clear InputError is the answer to bad input; anything else
// thrown (or a crash, a hang, a sanitizer report) is a finding.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "rosto/core/error.hpp"

namespace rosto::fuzz {

inline std::string_view bytesOf(const uint8_t* data, size_t size) {
    return {reinterpret_cast<const char*>(data), size};
}

template <typename F>
int expectInputErrorOnly(F&& f) {
    try {
        f();
    } catch (const core::InputError&) {
    }
    return 0;
}

}  // namespace rosto::fuzz
