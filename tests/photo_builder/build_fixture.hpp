#pragma once

// What the photo builder's end-to-end tests share: the detector, the built-in presenter's shapes,
// the test portrait, the build's options, and a fixture with a folder for each test's session.

#include <gtest/gtest.h>

#include <filesystem>
#include <optional>
#include <string>

#include "rosto/photo_builder/base_builder.hpp"
#include "rosto/photo_builder/session.hpp"
#include "rosto/ui/photo.hpp"
#include "support/face_photos.hpp"
#include "support/photo_session.hpp"
#include "support/tables.hpp"
#include "support/temp_dir.hpp"

namespace rosto::photo_builder {

inline const LandmarkDetector& detector() {
    static const LandmarkDetector d;
    return d;
}

inline const synth::ImageBase& presenterShapes() {
    static const synth::ImageBase b =
        synth::loadImageBase(ROSTO_BUILT_PRESENTER_DIR, test::shippedTables());
    return b;
}

struct TestPortrait {
    synth::RgbaImage image;
    Landmarks points{};
};

inline std::optional<TestPortrait> testPortrait() {
    TestPortrait p;
    p.image = ui::loadPhoto(test::testFace("luciano.png")).image;
    const auto faces = detector().detect(p.image);
    if (faces.empty()) {
        return std::nullopt;
    }
    p.points = faces[0].points;
    return p;
}

inline BuildOptions options() {
    BuildOptions o;
    o.name = "Luciano (test)";
    o.consent = "Test portrait, CC0 1.0 (MAX-Facial-Recognizer assets); for tests only";
    o.source = "tests/photo_builder";
    o.expectedShapes = &presenterShapes();
    return o;
}

// Every finding of one severity, one per line, "file: text".
inline std::string findings(const BuildReport& r, Severity s) {
    std::string out;
    for (const auto& f : r.general) {
        if (f.severity == s) {
            out += "(general): " + f.text + "\n";
        }
    }
    for (const auto& p : r.photos) {
        for (const auto& f : p.findings) {
            if (f.severity == s) {
                out += p.file + ": " + f.text + "\n";
            }
        }
    }
    return out;
}

// Each test gets the test portrait, the shipped tables and a folder of its own; `photos` is where
// its session goes.
class BuildBase : public ::testing::Test {
  protected:
    void SetUp() override {
        face = testPortrait();
        ASSERT_TRUE(face) << "dlib found no face on the test portrait";
    }
    // The session made from the test portrait (every viseme's mouth shape moved onto it),
    // written to `photos` and built.
    BuildResult buildTheTestSession() const {
        test::writeSession(face->image, face->points, presenterShapes(), tables, photos);
        return buildBase(readSession(photos, tables), options(), detector(), tables);
    }
    std::optional<TestPortrait> face;
    const synth::PhoneticTables& tables = test::shippedTables();
    test::TempDir dir;
    const std::filesystem::path photos = dir.path() / "fotos";
};

}  // namespace rosto::photo_builder
