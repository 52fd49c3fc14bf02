#pragma once

#include <filesystem>

#include "rosto/synth/head_motion.hpp"
#include "rosto/synth/image_base.hpp"
#include "rosto/synth/viseme_track.hpp"

namespace rosto::cli {

// Writes DIR/frame_00000.png... for the whole track at `fps` (the folder must exist), the head
// moved by `head` (nullptr: still); returns how many.
long writeFrames(const synth::VisemeTrack& track, const synth::ImageBase& base, double fps,
                 const std::filesystem::path& dir, const synth::HeadMotion* head);

}  // namespace rosto::cli
