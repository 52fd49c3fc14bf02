#pragma once

// The size a PNG or JPEG says it has, read from its first bytes before anything is decoded: a
// hostile file must not make a decoder allocate first. The photo loader and the script checker
// (a logo) both bound images by it.

#include <string_view>
#include <utility>

namespace rosto::core {

// Bytes enough for a PNG's signature and header (IHDR comes first).
inline constexpr size_t kPngHeaderBytes = 24;

// {width, height}, or {0, 0} when the bytes are neither a PNG (signature and IHDR) nor a JPEG
// whose start-of-frame can be found in them.
std::pair<long long, long long> declaredImageSize(std::string_view bytes);

// A PNG's signature and header chunk at the start of `bytes`.
bool isPng(std::string_view bytes);

}  // namespace rosto::core
