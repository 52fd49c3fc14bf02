#pragma once

#include <filesystem>

#include "rosto/synth/image_base.hpp"
#include "rosto/synth/viseme_track.hpp"

namespace rosto::cli {

// Writes DIR/frame_00000.png... for the whole track at `fps` (the folder must exist); returns
// how many.
long writeFrames(const synth::VisemeTrack& track, const synth::ImageBase& base, double fps,
                 const std::filesystem::path& dir);

}  // namespace rosto::cli
