#pragma once

// Photo sessions made from one real face, for the photo builder's tests and benchmark: the
// portrait as the base face, and for every viseme the portrait with its lips and jaw moved to the
// shape a reference base (the built-in presenter) has for that viseme — the eyes, nose and the
// rest of the head untouched — then moved a little as a head moves between shots.

#include <filesystem>
#include <functional>

#include "rosto/photo_builder/registration.hpp"
#include "rosto/synth/image_base.hpp"
#include "rosto/synth/phonetic_tables.hpp"
#include "support/face_photos.hpp"

namespace rosto::test {

// The portrait with its mouth as `shapes` has viseme v (relative to its rest pose), scaled to the
// portrait's mouth width.
synth::RgbaImage withMouthOf(const synth::RgbaImage& portrait,
                             const photo_builder::Landmarks& points, const synth::ImageBase& shapes,
                             synth::VisemeId v, synth::VisemeId rest);

// The head moved between shots: photo i of a session, a rotation under 1.5°, a shift under 3 px,
// a scale within 1.5% (the same for the same i).
Similarity headMovement(int i, int width, int height);

// Writes base.png and NN.png (by canonical index) into `dir`; `edit(v, image)` may change a
// viseme photo before it is written (to make a bad session).
void writeSession(const synth::RgbaImage& portrait, const photo_builder::Landmarks& points,
                  const synth::ImageBase& shapes, const synth::PhoneticTables& tables,
                  const std::filesystem::path& dir,
                  const std::function<void(synth::VisemeId, synth::RgbaImage&)>& edit = {});

}  // namespace rosto::test
