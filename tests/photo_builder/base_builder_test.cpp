// The presenter builder end to end, on photo sessions made from the shared test portrait: its
// mouth moved into each viseme's shape, the head moved a little between shots.

#include "rosto/photo_builder/base_builder.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iostream>

#include "build_fixture.hpp"
#include "face_geometry.hpp"
#include "rosto/core/error.hpp"
#include "rosto/synth/png_io.hpp"
#include "rosto/synth/rbf_warp.hpp"
#include "rosto/synth/renderer.hpp"
#include "rosto/synth/transcription.hpp"
#include "rosto/synth/viseme_track.hpp"
#include "rosto/ui/photo.hpp"
#include "support/exif.hpp"
#include "support/photo_session.hpp"
#include "support/tables.hpp"
#include "support/temp_dir.hpp"

namespace rosto::photo_builder {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

// All 68 `points` as hand points.
MarkedPoints allMarked(const Landmarks& points) {
    MarkedPoints marked;
    for (size_t i = 0; i < points.size(); ++i) {
        marked[i] = points[i];
    }
    return marked;
}

// `points` with each upper eyelid marked on the lower one: eyes shut, as hand points.
MarkedPoints shutEyes(const Landmarks& points) {
    MarkedPoints marked = allMarked(points);
    for (const auto& [upper, lower] :
         {std::pair{37, 41}, std::pair{38, 40}, std::pair{43, 47}, std::pair{44, 46}}) {
        marked[static_cast<size_t>(upper)] = synth::Point2{
            points[static_cast<size_t>(upper)].x, points[static_cast<size_t>(lower)].y - 1};
    }
    return marked;
}

TEST_F(BuildBase, ASessionFromOneFaceBuildsABaseThatLoadsAndSpeaks) {
    const BuildResult result = buildTheTestSession();
    std::cout << reportText(result.report);
    const BuildReport& r = result.report;
    ASSERT_FALSE(r.failed()) << findings(r, Severity::Error);
    EXPECT_EQ(findings(r, Severity::Warning), "") << "a clean session has nothing to look at";
    ASSERT_EQ(r.photos.size(), 35u);
    EXPECT_EQ(r.photos[0].file, "base.png");
    EXPECT_EQ(r.photos[1].file, "01.png");
    EXPECT_EQ(r.photos[1].role, "01 <#>");
    EXPECT_EQ(r.photos[34].role, "34 <o>");
    for (size_t i = 1; i < r.photos.size(); ++i) {
        EXPECT_TRUE(r.photos[i].registered) << r.photos[i].file;
        EXPECT_LT(r.photos[i].residualMaxPx, 2.0) << r.photos[i].file;
        EXPECT_EQ(r.photos[i].faces, 1) << r.photos[i].file;
        for (const double g : r.photos[i].gain) {
            EXPECT_NEAR(g, 1.0, 0.05) << r.photos[i].file << ": the same light in every photo";
        }
    }

    // Written, it loads like any base and the renderer speaks with it.
    writeBuild(result, tables, dir.path() / "luciano", false);
    const synth::ImageBase base = synth::loadImageBase(dir.path() / "luciano", tables);
    EXPECT_EQ(base.consent, options().consent);
    EXPECT_EQ(base.anchorNames.size(), 32u);  // with N1-N3: this crop reaches the nose
    // The inner lip anchors, detected by dlib: in every key image between the outer lips, and
    // each upper and lower pair at least 2 px apart (where the lips meet they coincide, and the
    // warp would be singular).
    const auto named = [&](const char* name) {
        const auto at = std::find(base.anchorNames.begin(), base.anchorNames.end(), name);
        return static_cast<size_t>(at - base.anchorNames.begin());
    };
    ASSERT_LT(named("I6"), base.anchorNames.size());
    for (const auto& m : base.mouths) {
        const auto& a = m.anchors;
        EXPECT_GT(a[named("I1")].y, a[named("P1")].y);
        EXPECT_LT(a[named("I2")].y, a[named("P2")].y);
        for (const auto& [upper, lower] :
             {std::pair{"I1", "I2"}, std::pair{"I3", "I4"}, std::pair{"I5", "I6"}}) {
            EXPECT_GE(a[named(lower)].y - a[named(upper)].y, 2.0 - 1e-3) << upper;
        }
    }
    // and every transition's in-between warp can be fitted
    for (const auto& from : base.mouths) {
        for (const auto& to : base.mouths) {
            std::vector<synth::Point2> half(from.anchors.size());
            for (size_t i = 0; i < half.size(); ++i) {
                half[i] = {(from.anchors[i].x + to.anchors[i].x) / 2,
                           (from.anchors[i].y + to.anchors[i].y) / 2};
            }
            ASSERT_TRUE(synth::RbfWarpSet::fit(half, {&from.anchors, &to.anchors}).has_value());
        }
    }
    EXPECT_TRUE(std::filesystem::exists(dir.path() / "luciano" / "contact-sheet.png"));
    EXPECT_TRUE(std::filesystem::exists(dir.path() / "luciano" / "report.txt"));
    std::ifstream html(dir.path() / "luciano" / "report.html");
    const std::string page((std::istreambuf_iterator<char>(html)),
                           std::istreambuf_iterator<char>());
    EXPECT_THAT(page, HasSubstr(options().consent));
    EXPECT_THAT(page, HasSubstr("data:image/jpeg;base64,"));

    // The closed mouth of <p1> and the open one of <a> differ where the mouth is, and the base
    // face outside the mask is the same in both frames.
    synth::Renderer renderer(base);
    synth::RgbaImage closed, open;
    const auto p1 = *tables.findViseme("p1");
    const auto a = *tables.findViseme("a");
    renderer.renderFrame({p1, p1, 0, base.mouths[p1].anchors}, closed);
    renderer.renderFrame({a, a, 0, base.mouths[a].anchors}, open);
    long changed = 0, changedOutside = 0;
    for (int y = 0; y < base.face.height; ++y) {
        for (int x = 0; x < base.face.width; ++x) {
            const bool differs = std::abs(closed.at(x, y)[0] - open.at(x, y)[0]) > 24;
            const bool inCrop = x >= base.cropX && y >= base.cropY &&
                                x < base.cropX + base.cropWidth() &&
                                y < base.cropY + base.cropHeight();
            changed += differs;
            changedOutside += differs && !inCrop;
        }
    }
    EXPECT_GT(changed, 200) << "the mouth moves";
    EXPECT_EQ(changedOutside, 0);
}

// One photo mislabelled (<p1> and <a> swapped), one without a face, one a phone's portrait stored
// sideways with its EXIF tag: each gets its line, and the build is refused for the face.
TEST_F(BuildBase, ABadSessionGetsTheRightReportLines) {
    const auto p1 = *tables.findViseme("p1");
    const auto a = *tables.findViseme("a");
    test::writeSession(
        face->image, face->points, presenterShapes(), tables, photos,
        [&](synth::VisemeId v, synth::RgbaImage& photo) {
            if (v == p1 || v == a) {  // each gets the other's mouth
                photo = test::withMouthOf(face->image, face->points, presenterShapes(),
                                          v == p1 ? a : p1, tables.restViseme());
            } else if (tables.visemes()[v].index == 12) {  // the lens cap on
                for (size_t i = 0; i < photo.pixels.size(); ++i) {
                    photo.pixels[i] = i % 4 == 3 ? 255 : static_cast<uint8_t>(40 + i % 7);
                }
            }
        });
    // 10: as a phone stores a portrait: turned a quarter to the left, with tag 6 to turn it back.
    const synth::RgbaImage upright = synth::readPngRgba(photos / "10.png");
    std::filesystem::remove(photos / "10.png");
    std::ofstream(photos / "10.jpg", std::ios::binary)
        << test::withExifOrientation(ui::encodeJpeg(ui::uprightByExif(upright, 8), 95), 6);

    const BuildResult result =
        buildBase(readSession(photos, tables), options(), detector(), tables);
    const std::string report = reportText(result.report);
    std::cout << report;
    EXPECT_TRUE(result.report.failed());
    EXPECT_TRUE(result.base.mouths.empty()) << "no base from a failed build";
    EXPECT_THAT(report, HasSubstr("ERROR  12.png (12 <l3>): no face found"));
    EXPECT_THAT(report, HasSubstr("note  10.jpg (10 <l1>): EXIF orientation 6: turned upright"));
    EXPECT_THAT(report,
                HasSubstr("WARNING  02.png (02 <p1>): the mouth does not have the shape of <p1>"));
    EXPECT_THAT(report,
                HasSubstr("WARNING  26.png (26 <a>): the mouth does not have the shape of <a>"));
    // and as [a] must open more than [p1], the swap is refused
    EXPECT_THAT(report, HasSubstr("ERROR  26.png (26 <a>): <a> opens the mouth no further than "
                                  "<p1> (by -0.1"));
    EXPECT_EQ(result.report.count(Severity::Error), 2);
    const std::string page = reportHtml(result.report, result.base, tables);
    EXPECT_THAT(page, HasSubstr("<div class=\"ERROR\">ERROR: no face found"));
    EXPECT_THAT(page, HasSubstr("10.jpg<br>10 &lt;l1&gt;<br>400x400 (EXIF 6)"));
    const PhotoReport& turned = result.report.photos[10];
    EXPECT_EQ(turned.file, "10.jpg");
    EXPECT_EQ(turned.exifOrientation, 6);
    EXPECT_TRUE(turned.registered) << "upright, the face is found and registered";
    EXPECT_LT(turned.residualMaxPx, 2.0);
    EXPECT_EQ(turned.width, 400);
    // Nothing else is suspected: the only warnings are the swapped pair's.
    EXPECT_EQ(result.report.count(Severity::Warning), 2)
        << findings(result.report, Severity::Warning);
}

// What a photographer gets wrong, one photo each: out of focus, over-exposed, a colour cast, the
// head tilted, a second person in the frame; and the base face with the eyes shut.
TEST_F(BuildBase, EachPhotographersMistakeIsNamed) {
    const auto blur = [](synth::RgbaImage& photo) {
        const synth::RgbaImage sharp = photo;
        const int r = 3;
        for (int y = r; y < photo.height - r; ++y) {
            for (int x = r; x < photo.width - r; ++x) {
                for (int c = 0; c < 3; ++c) {
                    int sum = 0;
                    for (int dy = -r; dy <= r; ++dy) {
                        for (int dx = -r; dx <= r; ++dx) {
                            sum += sharp.at(x + dx, y + dy)[c];
                        }
                    }
                    photo.at(x, y)[c] = static_cast<uint8_t>(sum / ((2 * r + 1) * (2 * r + 1)));
                }
            }
        }
    };
    const auto scaleChannels = [](synth::RgbaImage& photo, double r, double g, double b) {
        for (size_t i = 0; i < photo.pixels.size(); i += 4) {
            const double k[3] = {r, g, b};
            for (size_t c = 0; c < 3; ++c) {
                photo.pixels[i + c] =
                    static_cast<uint8_t>(std::min(255.0, std::round(photo.pixels[i + c] * k[c])));
            }
        }
    };
    test::writeSession(
        face->image, face->points, presenterShapes(), tables, photos,
        [&](synth::VisemeId v, synth::RgbaImage& photo) {
            switch (tables.visemes()[v].index) {
                case 5:
                    blur(photo);
                    break;
                case 8:
                    scaleChannels(photo, 1.45, 1.45, 1.45);
                    break;
                case 9:
                    scaleChannels(photo, 1.0, 0.95, 0.75);
                    break;
                case 11:  // tilted by 16° about the face
                    photo = test::transformed(photo, test::Similarity{16, 1, 90, -40}, 400, 400);
                    break;
                case 14: {  // someone behind, at the side
                    synth::RgbaImage wide(760, 400);
                    for (int y = 0; y < 400; ++y) {
                        for (int x = 0; x < 760; ++x) {
                            const uint8_t* from =
                                x < 400 ? photo.at(x, y) : face->image.at(x - 360, y);
                            std::copy(from, from + 4, wide.at(x, y));
                        }
                    }
                    photo = wide;
                    break;
                }
                default:
                    break;
            }
        });
    // The base face with its eyes shut, as its landmarks say: the upper lids marked on the lower
    // ones (dlib's points follow real eyelids; these are given by hand so that the check, not
    // the detector, is what is tested here).
    BuildOptions o = options();
    o.handPoints["base.png"] = shutEyes(face->points);
    const BuildResult result = buildBase(readSession(photos, tables), o, detector(), tables);
    const std::string report = reportText(result.report);
    std::cout << report;
    EXPECT_THAT(report, HasSubstr("WARNING  base.png (base face): the eyes look closed"));
    EXPECT_THAT(report, HasSubstr("WARNING  05.png (05 <f2>): blurred"));
    EXPECT_THAT(report, HasSubstr("WARNING  08.png (08 <s1>): lit very differently"));
    EXPECT_THAT(report, HasSubstr("WARNING  09.png (09 <s2>): colour differs"));
    EXPECT_THAT(report, HasSubstr("WARNING  11.png (11 <l2>): the face is not frontal"));
    EXPECT_THAT(report, HasSubstr("WARNING  14.png (14 <ʃ1>): 2 faces; the largest is used"));
    EXPECT_FALSE(result.report.failed()) << findings(result.report, Severity::Error);
    // Each fault named once, where it is.
    EXPECT_EQ(result.report.count(Severity::Warning), 6)
        << findings(result.report, Severity::Warning);
}

// An eyes-closed photo gives the base its blink: the region of eyes and brows, feathered at its
// edge. Its landmarks are marked by hand with the lids shut (the picture is the portrait's own
// open eyes, so the test sees where the region goes, not what dlib makes of shut eyes); without
// them the open eyes are reported.
TEST_F(BuildBase, AnEyesClosedPhotoGivesTheBlink) {
    test::writeSession(face->image, face->points, presenterShapes(), tables, photos);
    synth::writePng(photos / "olhos-fechados.png", face->image);
    const BuildResult open = buildBase(readSession(photos, tables), options(), detector(), tables);
    EXPECT_THAT(reportText(open.report),
                HasSubstr("WARNING  olhos-fechados.png (eyes closed): the eyes look open"));

    BuildOptions o = options();
    o.handPoints["olhos-fechados.png"] = shutEyes(face->points);
    const BuildResult shut = buildBase(readSession(photos, tables), o, detector(), tables);
    ASSERT_FALSE(shut.report.failed()) << reportText(shut.report);
    EXPECT_EQ(shut.report.count(Severity::Warning), 0) << reportText(shut.report);
    const synth::ImageBase& base = shut.base;
    ASSERT_FALSE(base.eyesClosed.pixels.empty());
    // Over the eyes and brows of the base face, and the same picture there (it is the same
    // photo): registered in place.
    const auto onFace = detector().detect(base.face).at(0).points;
    for (size_t i = 17; i <= 47; ++i) {
        if (i >= 27 && i < 36) {
            continue;  // the nose
        }
        EXPECT_GT(onFace[i].x, base.eyesX) << i;
        EXPECT_LT(onFace[i].x, base.eyesX + base.eyesClosed.width) << i;
        EXPECT_GT(onFace[i].y, base.eyesY) << i;
        EXPECT_LT(onFace[i].y, base.eyesY + base.eyesClosed.height) << i;
    }
    double difference = 0;
    const int cx = base.eyesClosed.width / 2, cy = base.eyesClosed.height / 2;
    for (int c = 0; c < 3; ++c) {
        difference += std::abs(base.eyesClosed.at(cx, cy)[c] -
                               base.face.at(base.eyesX + cx, base.eyesY + cy)[c]);
    }
    EXPECT_LT(difference, 30);
    EXPECT_EQ(base.eyesClosed.at(0, 0)[3], 0) << "feathered at the edge";
    EXPECT_EQ(base.eyesClosed.at(base.eyesClosed.width / 2, base.eyesClosed.height / 2)[3], 255);
    writeBuild(shut, tables, dir.path() / "base", false);
    const synth::ImageBase loaded = synth::loadImageBase(dir.path() / "base", tables);
    EXPECT_EQ(loaded.eyesClosed.width, base.eyesClosed.width);
    EXPECT_EQ(loaded.eyesX, base.eyesX);
}

// A smile photo measures how this sitter smiles (in eye distances), kept in the base; a photo
// whose corners did not rise is no smile: a warning, and the average face's.
TEST_F(BuildBase, ASmilePhotoMeasuresTheSittersSmile) {
    test::writeSession(face->image, face->points, presenterShapes(), tables, photos);
    synth::writePng(photos / "sorriso.png", face->image);
    const double iod = geometry::eyeCentresApart(face->points);
    Landmarks smiling = face->points;
    smiling[48].x -= 0.04 * iod, smiling[54].x += 0.04 * iod;
    smiling[48].y -= 0.07 * iod, smiling[54].y -= 0.07 * iod;
    BuildOptions o = options();
    o.handPoints["sorriso.png"] = allMarked(smiling);
    const BuildResult built = buildBase(readSession(photos, tables), o, detector(), tables);
    ASSERT_FALSE(built.report.failed()) << reportText(built.report);
    ASSERT_TRUE(built.base.smile.has_value());
    EXPECT_NEAR(built.base.smile->out, 0.04, 0.01);
    EXPECT_NEAR(built.base.smile->up, 0.07, 0.01);
    EXPECT_NEAR(built.base.smile->lids, 0, 0.01);
    EXPECT_THAT(reportText(built.report), HasSubstr("sorriso.png (smile): the smile: the mouth's "
                                                    "corners 0.04"));
    writeBuild(built, tables, dir.path() / "base", false);
    const synth::ImageBase loaded = synth::loadImageBase(dir.path() / "base", tables);
    ASSERT_TRUE(loaded.smile.has_value());
    EXPECT_NEAR(loaded.smile->up, built.base.smile->up, 1e-4);

    o.handPoints["sorriso.png"] = allMarked(face->points);
    const BuildResult unsmiling = buildBase(readSession(photos, tables), o, detector(), tables);
    ASSERT_FALSE(unsmiling.report.failed()) << reportText(unsmiling.report);
    EXPECT_FALSE(unsmiling.base.smile.has_value());
    EXPECT_THAT(reportText(unsmiling.report),
                HasSubstr("WARNING  sorriso.png (smile): the mouth's corners are no higher"));
}

// A photo where detection fails builds with its points marked by hand, and the report says so;
// with some of the 68 missing, the build names them.
TEST_F(BuildBase, HandMarkedPointsStandInForDetection) {
    const synth::VisemeId l3 = *tables.findViseme("l3");
    Landmarks marked{};
    test::writeSession(face->image, face->points, presenterShapes(), tables, photos,
                       [&](synth::VisemeId v, synth::RgbaImage& photo) {
                           if (v != l3) {
                               return;
                           }
                           marked = detector().detect(photo)[0].points;
                           // Grey out the eyes: the detector no longer finds a face there.
                           for (int y = 100; y < 175; ++y) {
                               for (int x = 100; x < 300; ++x) {
                                   std::fill(photo.at(x, y), photo.at(x, y) + 3, uint8_t{128});
                               }
                           }
                       });
    ASSERT_TRUE(detector().detect(synth::readPngRgba(photos / "12.png")).empty())
        << "the test needs a photo the detector gives up on";
    BuildOptions o = options();
    for (size_t i = 0; i < marked.size(); ++i) {
        o.handPoints["12.png"][i] = marked[i];
    }
    const BuildResult result = buildBase(readSession(photos, tables), o, detector(), tables);
    EXPECT_FALSE(result.report.failed()) << reportText(result.report);
    const PhotoReport& r = result.report.photos[12];
    EXPECT_EQ(r.file, "12.png");
    EXPECT_TRUE(r.handPoints);
    EXPECT_TRUE(r.registered);
    EXPECT_THAT(reportText(result.report),
                HasSubstr("note  12.png (12 <l3>): 68 of the 68 points marked by hand"));

    // A reference point marked 15 px off (the nose tip, iBUG 31): the finding says so in full
    // (a fixed buffer once cut it before its advice).
    BuildOptions misplaced = o;
    misplaced.handPoints["12.png"][30] = synth::Point2{marked[30].x + 15, marked[30].y};
    const std::string off =
        reportText(buildBase(readSession(photos, tables), misplaced, detector(), tables).report);
    EXPECT_THAT(off, HasSubstr("WARNING  12.png (12 <l3>): the eye and nose points disagree with "
                               "the base face's by up to "));
    EXPECT_THAT(off, HasSubstr("or a point is misplaced (check with rosto landmarks)"));

    o.handPoints["12.png"][48].reset();
    for (size_t i = 60; i < 68; ++i) {
        o.handPoints["12.png"][i].reset();
    }
    o.handPoints["99.png"][0] = synth::Point2{1, 1};
    const BuildResult partial = buildBase(readSession(photos, tables), o, detector(), tables);
    EXPECT_TRUE(partial.report.failed());
    const std::string text = reportText(partial.report);
    EXPECT_THAT(text,
                HasSubstr("ERROR  12.png (12 <l3>): no face found, and the hand-marked points "
                          "lack points 49, 61-68"));
    EXPECT_THAT(text, HasSubstr("WARNING  --points: 99.png is not a photo of this session"));
}

// Nothing is half-written: an existing folder is kept unless --force, and --force replaces only
// an image base; a build that fails to write leaves no temporary folder.
TEST_F(BuildBase, TheOutputFolderIsNeverLeftHalfWritten) {
    const BuildResult result = buildTheTestSession();
    ASSERT_FALSE(result.report.failed());
    const auto error = [&](const std::filesystem::path& out, bool force) {
        try {
            writeBuild(result, tables, out, force);
        } catch (const std::exception& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    const auto mine = dir.path() / "documentos";
    std::filesystem::create_directories(mine);
    std::ofstream(mine / "carta.txt") << "importante";
    EXPECT_THAT(error(mine, false), HasSubstr("already exists; refusing to overwrite"));
    EXPECT_THAT(error(mine, true), HasSubstr("is not an image base"));
    EXPECT_TRUE(std::filesystem::exists(mine / "carta.txt"));

    const auto out = dir.path() / "base";
    EXPECT_EQ(error(out, false), "");
    EXPECT_THAT(error(out, false), HasSubstr("already exists"));
    std::ofstream(out / "extra.txt") << "x";
    EXPECT_EQ(error(out, true), "") << "--force replaces an image base";
    EXPECT_FALSE(std::filesystem::exists(out / "extra.txt"));
    EXPECT_NO_THROW(synth::loadImageBase(out, tables));

    std::ofstream(dir.path() / "arquivo") << "x";
    EXPECT_THAT(error(dir.path() / "arquivo" / "base", false), Not(""));
    for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
        EXPECT_THAT(entry.path().filename().string(), Not(HasSubstr(".building-")))
            << "a temporary folder was left behind";
    }
    EXPECT_THAT(error(dir.path() / "arquivo", false), HasSubstr("is not a folder"));
}

// libdlib-data's model was trained on faces whose terms exclude commercial use: a build with it
// says so; one with the operator's own model does not.
TEST_F(BuildBase, TheReportSaysWhatTheLandmarkModelMayBeUsedFor) {
    test::writeSession(face->image, face->points, presenterShapes(), tables, photos);
    const PhotoSession session = readSession(photos, tables);
    const std::string withDlibs =
        reportText(buildBase(session, options(), detector(), tables).report);
    EXPECT_THAT(withDlibs, HasSubstr("note  landmarks by dlib's 68-point model (libdlib-data), "
                                     "trained on the iBUG 300-W faces, whose terms exclude "
                                     "commercial use"));
    BuildOptions own = options();
    own.landmarkModel = dir.path() / "licensed-68.dat";
    EXPECT_THAT(reportText(buildBase(session, own, detector(), tables).report),
                Not(HasSubstr("iBUG 300-W")));
}

TEST(BuildBaseOptions, RefusesWithoutConsent) {
    BuildOptions o;
    o.consent = "   ";
    PhotoSession session;
    try {
        buildBase(session, o, detector(), test::shippedTables());
        FAIL() << "built without consent";
    } catch (const core::InputError& e) {
        EXPECT_THAT(e.what(), HasSubstr("--consent: required"));
        EXPECT_THAT(e.what(), HasSubstr("LGPD"));
    }
}

// The nose does not move with the mouth: half-way through every transition it is where the base
// face has it. Without anchors on it the two key images' warps carried it apart (7.4 px from <i1>
// to <u>), and the mask's fading band, which reaches it, showed two noses.
TEST_F(BuildBase, TheNoseStaysStillThroughEveryTransition) {
    const BuildResult result = buildTheTestSession();
    ASSERT_FALSE(result.report.failed()) << findings(result.report, Severity::Error);
    const synth::ImageBase& base = result.base;
    EXPECT_NE(std::find(base.anchorNames.begin(), base.anchorNames.end(), "N1"),
              base.anchorNames.end())
        << "the crop reaches the nose: it should be anchored";
    // the nose's base where dlib finds it on the base face (iBUG 32, 34, 36)
    const auto faces = detector().detect(base.face);
    ASSERT_EQ(faces.size(), 1u);
    const std::vector<synth::Point2> nose = {faces[0].points[31], faces[0].points[33],
                                             faces[0].points[35]};
    synth::Renderer renderer(base);
    const auto n = static_cast<synth::VisemeId>(base.mouths.size());
    std::vector<synth::RgbaImage> held(static_cast<size_t>(n));
    for (synth::VisemeId v = 0; v < n; ++v) {
        renderer.renderFrame({v, v, 0, base.mouths[static_cast<size_t>(v)].anchors},
                             held[static_cast<size_t>(v)]);
    }
    synth::RgbaImage frame;
    int worst = 0;
    std::string worstPair;
    for (synth::VisemeId a = 0; a < n; ++a) {
        for (synth::VisemeId b = 0; b < n; ++b) {
            if (a == b) {
                continue;
            }
            renderer.renderFrame(synth::poseBetween(base, a, b, 0.5), frame);
            // a box about the nose's base, each pixel against the base face
            for (const synth::Point2 p : nose) {
                for (int dy = -4; dy <= 4; ++dy) {
                    for (int dx = -4; dx <= 4; ++dx) {
                        const int x = static_cast<int>(p.x) + dx;
                        const int y = static_cast<int>(p.y) + dy;
                        for (int c = 0; c < 3; ++c) {
                            // half-way, the two key images' noses dissolved where they are
                            const int mean = (held[static_cast<size_t>(a)].at(x, y)[c] +
                                              held[static_cast<size_t>(b)].at(x, y)[c] + 1) /
                                             2;
                            const int d = std::abs(frame.at(x, y)[c] - mean);
                            if (d > worst) {
                                worst = d;
                                worstPair = tables.visemes()[static_cast<size_t>(a)].name + " > " +
                                            tables.visemes()[static_cast<size_t>(b)].name;
                            }
                        }
                    }
                }
            }
        }
    }
    EXPECT_LE(worst, 8) << worstPair;  // 34 at <f1> > <a> without the nose's anchors
}

// Each key image's alpha marks its mouth's opening (docs/image-base.md), from dlib's inner lip
// points: the renderer dissolves the inside of the mouth faster than the skin where it is marked.
TEST_F(BuildBase, KeyImagesMarkTheMouthsOpeningBetweenTheInnerLips) {
    const BuildResult result = buildTheTestSession();
    ASSERT_FALSE(result.report.failed()) << findings(result.report, Severity::Error);
    const synth::ImageBase& base = result.base;
    const auto named = [&](const char* name) {
        const auto at = std::find(base.anchorNames.begin(), base.anchorNames.end(), name);
        return static_cast<size_t>(at - base.anchorNames.begin());
    };
    // How many pixels each key image marks wholly inside its opening; every pixel it marks at
    // all lies between its mouth corners and its outer lips, and a wholly marked one is off the
    // lips' outer edges.
    const auto wholly = [&](const char* viseme) {
        const synth::MouthImage& m = base.mouths[*tables.findViseme(viseme)];
        const auto& a = m.anchors;
        long count = 0;
        for (int y = 0; y < m.image.height; ++y) {
            for (int x = 0; x < m.image.width; ++x) {
                const uint8_t alpha = m.image.at(x, y)[3];
                if (alpha == 255) {
                    continue;
                }
                EXPECT_TRUE(x >= a[named("P3")].x - 1 && x <= a[named("P4")].x + 1 &&
                            y >= a[named("P1")].y && y <= a[named("P2")].y)
                    << viseme << ": (" << x << ", " << y << ") is not inside the lips";
                if (alpha == 0) {
                    ++count;
                    // inside the lips' flesh: a lip is several pixels thick
                    EXPECT_TRUE(y >= a[named("P1")].y + 2 && y <= a[named("P2")].y - 2)
                        << viseme << ": (" << x << ", " << y << ") is on the lips";
                }
            }
        }
        return count;
    };
    // The test session's mouths open little (the portrait's closed lips moved apart; dlib puts
    // the inner lips 1-3 px apart): the open vowels mark a few dozen pixels, the closed mouths
    // none wholly.
    for (const char* open : {"a", "ɐ", "ɔ", "k2"}) {
        EXPECT_GE(wholly(open), 20) << open;
    }
    for (const char* closed : {"#", "p1", "s2"}) {
        EXPECT_EQ(wholly(closed), 0) << closed;
    }
}

}  // namespace
}  // namespace rosto::photo_builder
