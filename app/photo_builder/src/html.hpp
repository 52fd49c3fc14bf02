#pragma once

// What the pages the photo builder writes (capture guide, build report) need: escaped text and
// pictures carried inline.

#include <string>

namespace rosto::photo_builder::html {

std::string escape(const std::string& s);
std::string base64(const std::string& bytes);

}  // namespace rosto::photo_builder::html
