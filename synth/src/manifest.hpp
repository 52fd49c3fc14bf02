#pragma once

// The image base's manifest read (docs/image-base.md), before any image is decoded: for the
// loader in image_base.cpp.

#include <filesystem>
#include <string>
#include <vector>

#include "rosto/synth/image_base.hpp"

namespace rosto::synth {

struct Manifest {
    ImageBase base;  // the text fields, the crop's place, anchor names and points; no images
    std::vector<bool> present;           // per viseme of the tables
    std::vector<std::string> mouthFile;  // per viseme
    std::string faceFile, maskFile, eyesFile;
    int cropW = 0;
    int cropH = 0;
};

// Every problem found is added to `problems` as "FILE:LINE: message"; an InputError for a
// manifest that is not one (no first line naming the format, or another version of it).
Manifest readManifest(std::string_view content, const std::string& manifestName,
                      const PhoneticTables& tables, std::vector<std::string>& problems);

}  // namespace rosto::synth
