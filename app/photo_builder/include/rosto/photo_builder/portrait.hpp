#pragma once

// A photographic presenter from one consenting portrait (docs/photo-session.md, "One
// portrait"): each viseme's posture moves the portrait's own lips, jaw and chin, the photo is
// warped with the RBF, the inside of the mouth is drawn in the portrait's colours, and the blink
// is the upper lids brought down over the eyes. The checks a portrait needs are in the report.

#include <filesystem>

#include "rosto/photo_builder/base_builder.hpp"

namespace rosto::photo_builder {

// `postures`: the posture table (config/presenter/postures.txt format) saying how each viseme
// opens the jaw and shapes the lips. core::InputError for what stops the build before it starts
// (no consent, a bad posture table); everything found in the portrait is in the report, and
// the build fails (no base) on any Error finding. `eyesClosed`, when given, is a second photo of
// the same session with the eyes shut: registered onto the portrait, it is the blink (else the
// lids are made from the portrait's own). `smile`, when given, is one of the same sitting
// smiling with the lips closed: it measures the presenter's smile (else an average face's).
BuildResult buildFromPortrait(const std::filesystem::path& portrait,
                              const std::filesystem::path& postures, const BuildOptions& options,
                              const LandmarkDetector& detector, const synth::PhoneticTables& tables,
                              const std::filesystem::path& eyesClosed = {},
                              const std::filesystem::path& smile = {});

}  // namespace rosto::photo_builder
