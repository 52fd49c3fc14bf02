#pragma once

#include <cstdint>
#include <string>

namespace rosto::test {

// `jpeg` with an EXIF APP1 segment holding one tag, Orientation (little-endian), put right after
// the SOI marker, the way a phone's camera writes it.
inline std::string withExifOrientation(const std::string& jpeg, uint16_t orientation) {
    std::string tiff = std::string("II*\0", 4) + std::string("\x08\0\0\0", 4);  // IFD at 8
    tiff += std::string("\x01\0", 2);                                           // one entry
    tiff += std::string("\x12\x01", 2) + std::string("\x03\0", 2);              // tag 274, SHORT
    tiff += std::string("\x01\0\0\0", 4);                                       // one value
    tiff += std::string(1, static_cast<char>(orientation & 0xFF)) + std::string(3, '\0');
    tiff += std::string(4, '\0');  // no next IFD
    const std::string payload = std::string("Exif\0\0", 6) + tiff;
    const size_t length = payload.size() + 2;
    std::string segment = "\xFF\xE1";
    segment += static_cast<char>(length >> 8);
    segment += static_cast<char>(length & 0xFF);
    return jpeg.substr(0, 2) + segment + payload + jpeg.substr(2);
}

}  // namespace rosto::test
