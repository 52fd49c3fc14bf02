#pragma once

// A session in which nothing moves: a camera that stored one frame again and again, or a person
// who never moved the mouth, gives a presenter that never speaks. Internal to the photo builder.

#include <vector>

#include "build_steps.hpp"
#include "rosto/synth/phonetic_tables.hpp"

namespace rosto::photo_builder {

// The base face as every viseme photo was registered onto it: its landmarks, its working region
// (`region`, where each Registered::region was cut) and its eyes' distance.
struct RestMouth {
    const Landmarks& face;
    const synth::RgbaImage& regionImage;
    Box region;
    double iod = 0;
};

// Errors on the viseme photos whose mouth is the base face's picture or another viseme's (from
// the landmarks and the pixels), on the articulations that must differ and do not ([a] opened
// no more than [p1], [u] no narrower than [i1]), and one for the session when most of its mouths
// are the same or unmoved. The rest viseme may be the base face's mouth.
void checkMovement(const RestMouth& rest, const std::vector<Registered>& registered,
                   const synth::PhoneticTables& tables, BuildReport& report);

}  // namespace rosto::photo_builder
