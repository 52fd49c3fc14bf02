#include "rosto/core/image_header.hpp"

#include <cstdint>

namespace rosto::core {

bool isPng(std::string_view b) {
    return b.size() >= kPngHeaderBytes &&
           b.substr(0, 8) == std::string_view("\x89PNG\r\n\x1a\n", 8) && b.substr(12, 4) == "IHDR";
}

std::pair<long long, long long> declaredImageSize(std::string_view b) {
    const auto byte = [&](size_t i) { return static_cast<long long>(static_cast<uint8_t>(b[i])); };
    if (isPng(b)) {
        return {byte(16) << 24 | byte(17) << 16 | byte(18) << 8 | byte(19),
                byte(20) << 24 | byte(21) << 16 | byte(22) << 8 | byte(23)};
    }
    if (b.size() < 4 || byte(0) != 0xFF || byte(1) != 0xD8) {
        return {0, 0};
    }
    for (size_t i = 2; i + 9 < b.size();) {  // JPEG: segments until a start-of-frame
        if (byte(i) != 0xFF) {
            return {0, 0};
        }
        const long long marker = byte(i + 1);
        const bool frame =
            marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
        if (frame) {
            return {byte(i + 7) << 8 | byte(i + 8), byte(i + 5) << 8 | byte(i + 6)};
        }
        i += 2 + static_cast<size_t>(byte(i + 2) << 8 | byte(i + 3));
    }
    return {0, 0};
}

}  // namespace rosto::core
