// One portrait into an image base (portrait.hpp): the checks, the visemes warped and their mouths
// filled in, the blink; then the same assembly as a session's.

#include "rosto/photo_builder/portrait.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>

#include "build_steps.hpp"
#include "face_geometry.hpp"
#include "photo_ops.hpp"
#include "portrait_geometry.hpp"
#include "portrait_mouth.hpp"
#include "portrait_review.hpp"
#include "rosto/photo_builder/session.hpp"
#include "rosto/synth/mask.hpp"
#include "rosto/synth/resample.hpp"

namespace rosto::photo_builder {

namespace {

using synth::Point2;

constexpr double kSmallFace = 250;    // px between the outer eye corners, at full size
constexpr double kOpenMouth = 0.035;  // the inner lips apart, of the eyes' distance
constexpr double kRing = 0.22;        // the fixed ring outside the jaw line, eye distances
// How far the mouth's corners may stand above the middle of the lips, in eye distances: neutral
// closed mouths read -0.07 to +0.035 (dlib on 24 faces of a group photo and the test portrait);
// past the first the corners are lowered in every viseme, past the second the portrait is a smile
constexpr double kSmileLift = 0.04, kSmileRefused = 0.09;
constexpr double kNeutralLift = 0.02;  // where lowered corners are put
constexpr double kCornerSkin = 0.26;   // how far past each corner its skin moves with it

double luma(const portrait::Rgb& c) {
    return 0.299 * c[0] + 0.587 * c[1] + 0.114 * c[2];
}

// Of the pixels between the inner lips, how many are tooth-white: bright as the eyes' whites,
// uncoloured.
std::pair<int, int> toothWhite(const Observed& o, const portrait::PhotoLight& light) {
    const Landmarks& f = *o.points;
    const synth::Contour inner = geometry::innerLipContour(f);
    int inside = 0, white = 0;
    for (int y = 0; y < o.image.height; ++y) {
        for (int x = 0; x < o.image.width; ++x) {
            if (!synth::insideContour(inner, {x + 0.5, y + 0.5})) {
                continue;
            }
            const uint8_t* p = o.image.at(x, y);
            const portrait::Rgb c = {double(p[0]), double(p[1]), double(p[2])};
            ++inside;
            white +=
                luma(c) > 0.75 * luma(light.sclera) &&
                *std::max_element(c.begin(), c.end()) - *std::min_element(c.begin(), c.end()) < 45;
        }
    }
    return {inside, white};
}

// Of the pixels in the eyes' boxes, how many are clipped white: glare on glasses.
std::pair<int, int> glare(const Observed& o) {
    const Landmarks& f = *o.points;
    const double iod = geometry::interOcular(f);
    int eyes = 0, clipped = 0;
    for (const size_t first : {size_t(36), size_t(42)}) {
        double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
        for (size_t i = first; i < first + 6; ++i) {
            x0 = std::min(x0, f[i].x), y0 = std::min(y0, f[i].y), x1 = std::max(x1, f[i].x),
            y1 = std::max(y1, f[i].y);
        }
        const double grow = 0.08 * iod;
        for (int y = std::max(0, int(y0 - grow)); y <= std::min(o.image.height - 1, int(y1 + grow));
             ++y) {
            for (int x = std::max(0, int(x0 - grow));
                 x <= std::min(o.image.width - 1, int(x1 + grow)); ++x) {
                const uint8_t* p = o.image.at(x, y);
                ++eyes;
                clipped += std::min({p[0], p[1], p[2]}) >= 250;
            }
        }
    }
    return {eyes, clipped};
}

// The mouth's corners above the middle of the lips (the inner lips' midpoint), in eye distances
// along the face's own vertical (the roll taken out): a smile lifts them.
// The face's own vertical, downwards: square to the line between the outer eye corners.
Point2 faceDown(const Landmarks& f) {
    const Point2 eyes = {f[dlib68::kEyeOuterRight].x - f[dlib68::kEyeOuterLeft].x,
                         f[dlib68::kEyeOuterRight].y - f[dlib68::kEyeOuterLeft].y};
    const double len = std::max(1e-9, std::hypot(eyes.x, eyes.y));
    return {-eyes.y / len, eyes.x / len};
}

double cornerLift(const Landmarks& f) {
    const double iod = geometry::interOcular(f);
    const Point2 down = faceDown(f);
    const auto depth = [&](int i) { return f[size_t(i)].x * down.x + f[size_t(i)].y * down.y; };
    const double middle = (depth(dlib68::kInnerUpper[1]) + depth(dlib68::kInnerLower[1])) / 2;
    const double corners = (depth(dlib68::kMouthLeft) + depth(dlib68::kMouthRight)) / 2;
    return iod > 0 ? (middle - corners) / iod : 0;
}

// The face with its mouth's corners brought down to `lift` above the lips' middle: the outer and
// inner corners by the whole amount, the lips' points between by less towards the middle.
Landmarks withCornersAt(const Landmarks& f, double lift) {
    Landmarks g = f;
    const double iod = geometry::interOcular(f);
    const double by = (cornerLift(f) - lift) * iod;
    if (!(by > 0)) {
        return g;
    }
    const Point2 down = faceDown(f);
    const double centreX = (f[dlib68::kMouthLeft].x + f[dlib68::kMouthRight].x) / 2;
    const double half = std::max(1.0, std::abs(f[dlib68::kMouthRight].x - centreX));
    for (size_t i = 48; i <= 67; ++i) {
        const double u = std::min(1.0, std::abs(f[i].x - centreX) / half);
        const double share = u * u;  // 1 at the corners, nothing at the middle
        g[i] = {f[i].x + down.x * by * share, f[i].y + down.y * by * share};
    }
    return g;
}

// What a portrait must be: the session's checks on a photo (no face, several, EXIF) and, for one
// photo that stands for all, frontal within 15°, the mouth closed and no teeth showing, a face
// large enough, the skin neither black nor blown out, and no glare over the eyes.
void checkPortrait(const Observed& o, const portrait::PhotoLight& light, PhotoReport& r) {
    const double turned = std::max(std::abs(r.pose.yawDegrees), std::abs(r.pose.rollDegrees));
    if (turned >= kFrontalPortraitWarningDegrees) {
        add(r, turned > kFrontalPortraitErrorDegrees ? Severity::Error : Severity::Warning,
            format("the face is not frontal (yaw %.0f°, roll %.0f°; an error beyond %.0f°, a "
                   "warning from %.0f°): one portrait is warped into every viseme, so it must "
                   "face the camera, the head upright",
                   r.pose.yawDegrees, r.pose.rollDegrees, kFrontalPortraitErrorDegrees,
                   kFrontalPortraitWarningDegrees));
    }
    const Landmarks& f = *o.points;
    const double iod = geometry::interOcular(f);
    double open = 0;  // the mean gap between the inner lips
    for (int k = 0; k < 3; ++k) {
        open += (f[dlib68::kInnerLower[k]].y - f[dlib68::kInnerUpper[k]].y) / 3 / iod;
    }
    if (open > kOpenMouth) {
        add(r, Severity::Error,
            format("the mouth is open (the lips %.2f eye distances apart; closed is under "
                   "%.3f): the portrait must be a neutral face, lips together, relaxed",
                   open, kOpenMouth));
    }
    if (const double lift = cornerLift(f); lift > kSmileLift) {
        add(r, lift > kSmileRefused ? Severity::Error : Severity::Warning,
            lift > kSmileRefused
                ? format("the mouth smiles (its corners %.3f eye distances above the lips' "
                         "middle; neutral is under %.3f, a smile past %.3f is refused): every "
                         "viseme would keep the smile and [u o] would not round; the portrait "
                         "must be a neutral face, lips relaxed",
                         lift, kSmileLift, kSmileRefused)
                : format("the mouth smiles a little (its corners %.3f eye distances above the "
                         "lips' middle; neutral is under %.3f): the corners are brought down to "
                         "%.3f in every viseme (the cheeks keep the smile); a neutral portrait "
                         "looks truer",
                         lift, kSmileLift, kNeutralLift));
    }
    const auto [inside, white] = toothWhite(o, light);
    if (inside >= 4 && white * 5 >= inside) {
        add(r, Severity::Error,
            format("teeth show between the lips (%.0f%% of the opening is tooth-white): the "
                   "portrait must have its lips together",
                   100.0 * white / inside));
    }
    const double full = iod * o.factor;
    if (full < kSmallFace) {
        add(r, Severity::Warning,
            format("the face is small (%.0f px between the outer eye corners, %.0f wanted): the "
                   "kiosk will enlarge it and it will look soft",
                   full, kSmallFace));
    }
    if (const double skin = luma(light.skin); skin < 40 || skin > 235) {
        add(r, Severity::Error,
            std::string(skin < 40 ? "the skin is nearly black" : "the skin is blown out") +
                format(" (brightness %.0f of 255 on the cheeks): light the face evenly and "
                       "expose for the skin",
                       skin));
    } else if (skin < 70 || skin > 215) {
        add(r, Severity::Warning,
            std::string(skin < 70 ? "the skin is very dark" : "the skin is very bright") +
                format(" (brightness %.0f of 255 on the cheeks): the inside of the mouth is "
                       "lit from it",
                       skin));
    }
    const auto [eyes, clipped] = glare(o);
    if (eyes > 0 && clipped * 20 > eyes) {
        add(r, Severity::Warning,
            format("glare over the eyes (%.0f%% of them clipped white): glasses off, or the light "
                   "moved so that it does not reflect",
                   100.0 * clipped / eyes));
    }
}

// Where the teeth's colour came from, and a warning when the eyes could not give it.
void tellTeethColour(const portrait::PhotoLight& light, PhotoReport& r) {
    const portrait::Rgb& t = light.teeth;
    if (light.scleraFound) {
        add(r, Severity::Note,
            format(
                "the teeth take the eyes' whites' balance (%.0f px of white): RGB %.0f %.0f %.0f",
                light.scleraPixels, t[0], t[1], t[2]));
        return;
    }
    add(r, Severity::Warning,
        format("the eyes' whites show too little to give the teeth their colour (%.0f px brighter "
               "than the skin and uncoloured, %.0f wanted): ",
               light.scleraPixels, portrait::kScleraPixels) +
            format("the teeth are coloured from the skin's light instead (RGB %.0f %.0f %.0f); a "
                   "larger, evenly lit portrait gives a truer white",
                   t[0], t[1], t[2]));
}

// The pairs a warp is fitted on, from the made picture's points to the portrait's; a point at
// (nearly) the place of one already given is left out: two centres at one place make the warp
// singular.
struct Anchors {
    std::vector<Point2> from, to;
    void add(Point2 a, Point2 b) {
        for (const Point2 q : from) {
            if (std::hypot(q.x - a.x, q.y - a.y) < 1.5) {
                return;
            }
        }
        from.push_back(a);
        to.push_back(b);
    }
    // the box's corners and the middles of its sides, where they are
    void fixBorder(const Box& b) {
        for (const double t : {0.0, 0.5, 1.0}) {
            for (const Point2 p :
                 {Point2{b.x + t * b.w, double(b.y)}, Point2{b.x + t * b.w, double(b.y + b.h)},
                  Point2{double(b.x), b.y + t * b.h}, Point2{double(b.x + b.w), b.y + t * b.h}}) {
                add(p, p);
            }
        }
    }
};

// A 3x3 binomial blur of the colour channels of `image` (alpha kept): what resampling keeps.
synth::RgbaImage blurred(const synth::RgbaImage& image) {
    synth::RgbaImage out = image;
    const int w = image.width, h = image.height;
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            for (int c = 0; c < 3; ++c) {
                int sum = 0;
                for (int dy = -1; dy <= 1; ++dy) {
                    for (int dx = -1; dx <= 1; ++dx) {
                        sum +=
                            (dx == 0 ? 2 : 1) * (dy == 0 ? 2 : 1) *
                            image.at(std::clamp(x + dx, 0, w - 1), std::clamp(y + dy, 0, h - 1))[c];
                    }
                }
                out.at(x, y)[c] = static_cast<uint8_t>((sum + 8) / 16);
            }
        }
    }
    return out;
}

// The portrait's finest detail: each pixel less its 3x3 blur, per colour channel.
struct Detail {
    int width = 0, height = 0;
    std::vector<int16_t> values;  // 3 per pixel
    explicit Detail(const synth::RgbaImage& image) : width(image.width), height(image.height) {
        const synth::RgbaImage soft = blurred(image);
        values.resize(size_t(width) * size_t(height) * 3);
        for (int y = 0; y < height; ++y) {
            for (int x = 0; x < width; ++x) {
                for (int c = 0; c < 3; ++c) {
                    values[(size_t(y) * size_t(width) + size_t(x)) * 3 + size_t(c)] =
                        static_cast<int16_t>(image.at(x, y)[c] - soft.at(x, y)[c]);
                }
            }
        }
    }
    const int16_t* at(Point2 p) const {
        const int x = std::clamp(int(std::lround(p.x)), 0, width - 1);
        const int y = std::clamp(int(std::lround(p.y)), 0, height - 1);
        return &values[(size_t(y) * size_t(width) + size_t(x)) * 3];
    }
};

// The box `b` of the portrait warped: its coarse content resampled (bicubic), its finest detail
// carried over from the portrait pixel for pixel. Resampling loses that detail wherever the warp
// moves by a fraction of a pixel (at half a pixel no interpolator keeps any), and the skin went
// soft whenever the mouth spoke (the chin kept 27-77 % of the portrait's Laplacian variance).
synth::RgbaImage warpKeepingDetail(const synth::RgbaImage& photo, const Detail& detail,
                                   const synth::RbfWarp& toPhoto, const Box& b) {
    // where each pixel comes from, one row and column past the box for the stretch
    const int w = b.w + 1, h = b.h + 1;
    std::vector<Point2> from(size_t(w) * size_t(h));
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            from[size_t(y) * size_t(w) + size_t(x)] = toPhoto({double(b.x + x), double(b.y + y)});
        }
    }
    synth::RgbaImage warped(b.w, b.h);
    for (int y = 0; y < b.h; ++y) {
        for (int x = 0; x < b.w; ++x) {
            synth::sampleBicubic(photo, from[size_t(y) * size_t(w) + size_t(x)], warped.at(x, y));
        }
    }
    const synth::RgbaImage coarse = blurred(warped);
    for (int y = 0; y < b.h; ++y) {
        for (int x = 0; x < b.w; ++x) {
            const Point2 p = from[size_t(y) * size_t(w) + size_t(x)];
            const Point2 right = from[size_t(y) * size_t(w) + size_t(x) + 1];
            const Point2 below = from[size_t(y + 1) * size_t(w) + size_t(x)];
            // where the skin is stretched each detail pixel covers more than one pixel, whose
            // neighbours repeat it: made up for, within 60 %; stretched past twice (the inner
            // lips as the mouth opens) the repeated pixels would draw streaks, and the detail
            // fades out
            const double area =
                std::abs((right.x - p.x) * (below.y - p.y) - (right.y - p.y) * (below.x - p.x));
            const double gain = std::clamp(std::pow(std::max(area, 1e-6), -0.75), 1.0, 1.6) *
                                portrait::smoothstep((area - 0.3) / 0.25);
            const int16_t* d = detail.at(p);
            uint8_t* out = warped.at(x, y);
            for (int c = 0; c < 3; ++c) {
                out[c] = static_cast<uint8_t>(
                    std::clamp(std::lround(coarse.at(x, y)[c] + gain * d[c]), 0L, 255L));
            }
        }
    }
    return warped;
}

// The jaw drops into what is below the chin: a portrait cut close under it has nothing there to
// move, and the warp smears its bottom edge.
void checkRoomBelowChin(const Frame& frame, const Landmarks& face,
                        const std::vector<presenter::Posture>& postures,
                        const presenter::Posture& rest, PhotoReport& r) {
    double drop = 0;
    for (const presenter::Posture& p : postures) {
        drop = std::max(drop, portrait::mouthModel(face, p, rest).jawDrop);
    }
    const double room = frame.image.height - 1 - face[dlib68::kChin].y;
    if (drop <= 0 || room >= 1.5 * drop) {
        return;
    }
    add(r, room < 0.5 * drop ? Severity::Error : Severity::Warning,
        format("the photo ends %.0f px below the chin and the jaw drops %.0f px for [a] (at "
               "least %.0f px wanted below it): the bottom of the face would smear as the "
               "mouth opens; take the portrait down to the shoulders",
               room, drop, 1.5 * drop));
}

// Viseme v: the frame warped to its posture with the portrait's detail, the inside of the mouth
// drawn.
Registered synthesise(const Frame& frame, const Landmarks& target, const portrait::MouthModel& m,
                      const portrait::PhotoLight& light, const Detail& detail, uint32_t seed,
                      PhotoReport& r) {
    Registered g;
    const Landmarks& face = frame.face;
    Anchors anchors;
    for (size_t i = 0; i < face.size(); ++i) {
        anchors.add(target[i], face[i]);
    }
    // the skin just beyond each corner of the mouth (its crease) goes with the corner, so that a
    // rounded mouth is narrow to the eye, not only at its landmarks
    for (const int corner : {dlib68::kMouthLeft, dlib68::kMouthRight}) {
        const Point2 c = face[size_t(corner)], t = target[size_t(corner)];
        const Point2 other =
            face[size_t(corner == dlib68::kMouthLeft ? dlib68::kMouthRight : dlib68::kMouthLeft)];
        const double d = std::max(1.0, std::hypot(c.x - other.x, c.y - other.y));
        const Point2 out = {(c.x - other.x) / d * kCornerSkin * frame.iod,
                            (c.y - other.y) / d * kCornerSkin * frame.iod};
        anchors.add({t.x + out.x, t.y + out.y}, {c.x + out.x, c.y + out.y});
    }
    // fixed: the region's border, and the neck a little below the chin
    const Box& b = frame.region;
    anchors.fixBorder(b);
    const Point2 neck = {face[dlib68::kChin].x, face[dlib68::kChin].y + 0.5 * frame.iod};
    anchors.add(neck, neck);
    // and a ring a third of an eye distance outside the jaw line: the jaw moves within it, the
    // neck, collar and cheeks beyond it do not
    const Point2 mouth = {(face[dlib68::kMouthLeft].x + face[dlib68::kMouthRight].x) / 2,
                          (face[dlib68::kMouthLeft].y + face[dlib68::kMouthRight].y) / 2};
    for (size_t i = 2; i <= 14; ++i) {
        const double dx = face[i].x - mouth.x, dy = face[i].y - mouth.y;
        const double d = std::max(1.0, std::hypot(dx, dy));
        const Point2 ring = {face[i].x + dx / d * kRing * frame.iod,
                             face[i].y + dy / d * kRing * frame.iod};
        anchors.add(ring, ring);
    }
    const auto warp = synth::RbfWarp::fit(anchors.from, anchors.to);
    if (!warp) {
        add(r, Severity::Error, "the posture could not be warped (degenerate landmarks)");
        return g;
    }
    g.region = warpKeepingDetail(frame.image, detail, *warp, b);
    g.region.makeOpaque();
    if (m.aperture > 0 || m.posture.tuck > 0) {  // else the portrait's own lips, as they are
        portrait::drawInside(g.region, b, m, geometry::innerLipContour(target), light, seed);
    }
    g.points = target;
    g.ok = true;
    r.registered = true;
    return g;
}

// The blink made from the portrait: each upper lid brought down to just above the lower one, as
// a lid closes. Column by column across each eye, the lid's skin between the crease (half-way to
// the brow, fixed) and the lid's margin is stretched down to the closed line, smoothed along the
// lid first (stretching the lid's own pixels drew its lashes and the iris into vertical
// streaks) and given back the portrait's grain; the lashes (each column's darkest pixel at the
// margin) are drawn along the closed line, thickest in the middle; below it the lower lid's skin
// down to its margin. Outside the eyes' corners nothing moves.
EyesShut closeEyes(const Frame& frame, const portrait::PhotoLight& light, PhotoReport& r) {
    EyesShut shut;
    const Landmarks& f = frame.face;
    shut.box = eyesRegion(frame);
    const Box& b = shut.box;
    shut.eyes.region = synth::cropOf(frame.image, b.x, b.y, b.w, b.h);
    const auto photo = [&](double x, double y) {
        uint8_t p[4];
        synth::sampleBilinear(frame.image, {x, y}, p);
        return portrait::Rgb{double(p[0]), double(p[1]), double(p[2])};
    };
    portrait::Noise grain{0x9e3779b9u};  // the same for the same portrait
    // each eye: its corners, the upper lid's and the lower lid's points between, the brow above
    struct Eye {
        size_t outer, upper1, upper2, inner, lower2, lower1, brow;
    };
    for (const Eye e : {Eye{36, 37, 38, 39, 40, 41, 19}, Eye{42, 43, 44, 45, 46, 47, 24}}) {
        const double left = std::min(f[e.outer].x, f[e.inner].x);
        const double right = std::max(f[e.outer].x, f[e.inner].x);
        if (!(right - left > 2)) {
            add(r, Severity::Warning,
                "the eyes could not be closed (their corners meet): no blink");
            return shut;
        }
        // a lid's line through its corners and two points, piecewise linear along x
        const auto line = [&](size_t a, size_t p1, size_t p2, size_t c, double x) {
            std::array<Point2, 4> q = {f[a], f[p1], f[p2], f[c]};
            std::sort(q.begin(), q.end(), [](Point2 m, Point2 n) { return m.x < n.x; });
            for (size_t i = 0; i + 1 < q.size(); ++i) {
                if (x <= q[i + 1].x || i + 2 == q.size()) {
                    const double t = q[i + 1].x > q[i].x ? (x - q[i].x) / (q[i + 1].x - q[i].x) : 0;
                    return q[i].y + (q[i + 1].y - q[i].y) * std::clamp(t, 0.0, 1.0);
                }
            }
            return q[0].y;
        };
        const double browY = f[e.brow].y;
        const double widest =
            std::max(1.0, std::max(f[e.lower1].y - f[e.upper1].y, f[e.lower2].y - f[e.upper2].y));
        // dlib's lid points lie on or just inside the margins
        struct Column {
            double margin, lower, closed, crease;
        };
        const auto columnAt = [&](double fx) {
            const double u = line(e.outer, e.upper1, e.upper2, e.inner, fx);
            const double l = line(e.outer, e.lower1, e.lower2, e.inner, fx);
            const double open = std::max(0.0, l - u);
            Column c;
            c.margin = u - 0.2 * open;
            c.lower = l + 0.1 * open;
            c.closed = l - 0.1 * open;
            c.crease = (c.margin + browY) / 2;
            return c;
        };
        // bounded whatever the points (a hand-points file may put them anywhere): the work per
        // pixel stays a few dozen samples
        const double lashReach = std::clamp(0.2 * widest, 1.0, 8.0);
        const double smoothing = std::clamp(0.12 * (right - left), 1.0, 12.0);  // along the lid
        // the lid's colour at a point of the source, smoothed along the lid
        const auto lidAt = [&](double x, double y) {
            portrait::Rgb sum{0, 0, 0};
            int n = 0;
            for (double dx = -smoothing; dx <= smoothing; dx += 1, ++n) {
                const portrait::Rgb c = photo(std::clamp(x + dx, left, right), y);
                for (size_t k = 0; k < 3; ++k) {
                    sum[k] += c[k];
                }
            }
            for (auto& k : sum) {
                k /= n;
            }
            return sum;
        };
        const double lashWidth = std::max(0.7, 0.12 * widest);
        for (int x = std::max(0, int(std::floor(left)) - b.x);
             x <= std::min(b.w - 1, int(std::ceil(right)) - b.x); ++x) {
            const double fx = x + b.x;
            const Column c = columnAt(std::clamp(fx, left, right));
            if (!(c.lower > c.margin + 0.5)) {
                continue;
            }
            const double across = std::clamp((fx - left) / (right - left), 0.0, 1.0);
            // at the corners, where the lids meet, the portrait is kept
            const double side = portrait::smoothstep(std::min(fx - left, right - fx) / 1.5);
            // the lashes: the darkest of the column at the margin
            portrait::Rgb lash = photo(fx, c.margin);
            for (double y = c.margin - lashReach; y <= c.margin + lashReach; y += 0.5) {
                const portrait::Rgb q = photo(fx, y);
                if (q[0] + q[1] + q[2] < lash[0] + lash[1] + lash[2]) {
                    lash = q;
                }
            }
            const double thick = lashWidth * (0.3 + 0.7 * std::pow(std::sin(M_PI * across), 0.6));
            const double lidEnd = c.closed - 0.5 * lashWidth;  // the lid's skin ends at the lashes
            for (int y = std::max(0, int(std::floor(c.crease)) - b.y);
                 y <= std::min(b.h - 1, int(std::ceil(c.lower + 1.5)) - b.y); ++y) {
                const double fy = y + b.y;
                portrait::Rgb paint{};
                double weight = side;
                if (fy <= lidEnd) {
                    // crease -> crease, closed line -> the margin less the lashes: stretched
                    const double t = (fy - c.crease) / std::max(1.0, lidEnd - c.crease);
                    const double from = c.crease + t * (c.margin - lashReach - c.crease);
                    paint = lidAt(fx, from);
                    // rounded over the eyeball, darker towards its edge
                    for (auto& k : paint) {
                        k *= 1.0 - 0.10 * t * t;
                    }
                    weight *= portrait::smoothstep(2 * t);  // at the crease, the portrait itself
                } else {  // below the lashes the lower lid's skin, from just below its margin
                    paint = lidAt(fx, c.lower + 0.5 * lashReach);
                    weight *= 1 - portrait::smoothstep((fy - c.lower) / 1.5);
                }
                const double dark = std::exp(-std::pow((fy - c.closed) / thick, 2));
                const double g = light.grain * grain.next();
                uint8_t* out = shut.eyes.region.at(x, y);
                for (size_t k = 0; k < 3; ++k) {
                    const double drawn = paint[k] + (lash[k] - paint[k]) * 0.9 * dark + g;
                    out[k] = static_cast<uint8_t>(
                        std::clamp(std::lround(out[k] + (drawn - out[k]) * weight), 0L, 255L));
                }
            }
        }
    }
    shut.eyes.ok = true;
    return shut;
}

}  // namespace

BuildResult buildFromPortrait(const std::filesystem::path& file,
                              const std::filesystem::path& posturesFile,
                              const BuildOptions& options, const LandmarkDetector& detector,
                              const synth::PhoneticTables& tables,
                              const std::filesystem::path& eyesClosed,
                              const std::filesystem::path& smile) {
    const auto started = std::chrono::steady_clock::now();
    BuildResult result;
    BuildReport& report = result.report;
    openReport(options, report);
    report.sessionDir = file.string();
    report.fromPortrait = true;
    const std::vector<presenter::Posture> postures = presenter::loadPostures(posturesFile, tables);
    const auto finish = [&]() {
        report.seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        return std::move(result);
    };
    Observed portrait = observe(file, "portrait", 0, options, detector, false);
    Frame frame = frameOf(portrait);
    report.faceX = frame.originX, report.faceY = frame.originY, report.faceFactor = portrait.factor;
    portrait::PhotoLight light;
    if (portrait.points) {
        light = portrait::lightOf(frame.image, frame.face);
        checkPortrait(portrait, light, portrait.report);
        tellTeethColour(light, portrait.report);
    }
    portrait.image = {};
    report.photos.push_back(std::move(portrait.report));
    if (report.failed() || frame.iod <= 0) {
        return finish();
    }
    const presenter::Posture& rest = postures[static_cast<size_t>(tables.restViseme())];
    // a slight smile taken out of every viseme (checkPortrait said so)
    const Landmarks neutral =
        cornerLift(frame.face) > kSmileLift ? withCornersAt(frame.face, kNeutralLift) : frame.face;
    checkRoomBelowChin(frame, neutral, postures, rest, report.photos[0]);
    if (report.failed()) {
        return finish();
    }
    std::vector<Registered> made(tables.visemes().size());
    const Detail detail(frame.image);
    for (size_t v = 0; v < made.size(); ++v) {
        PhotoReport r;
        r.file = report.photos[0].file;
        r.role = visemeLabel(tables, static_cast<synth::VisemeId>(v)) + " (made)";
        const Landmarks target = portrait::posed(neutral, postures[v], rest);
        made[v] = synthesise(frame, target, portrait::mouthModel(neutral, postures[v], rest), light,
                             detail, static_cast<uint32_t>(v + 1), r);
        report.photos.push_back(std::move(r));
    }
    // the blink: from a photo of the eyes shut where one was taken, else made
    EyesShut shut;
    if (!eyesClosed.empty()) {
        shut = registerEyesClosed(eyesClosed, options, detector, frame, report);
    } else {
        PhotoReport eyes;
        eyes.file = report.photos[0].file;
        eyes.role = "eyes closed (made)";
        shut = closeEyes(frame, light, eyes);
        shut.reportRow = report.photos.size();
        report.photos.push_back(std::move(eyes));
    }
    const std::optional<synth::SmileShape> smiled =
        measureSmile(smile, options, detector, frame, report);
    if (report.failed()) {
        return finish();
    }
    const double iod = frame.iod;
    assembleBase(frame, made, shut, options, tables, result);
    if (report.failed()) {
        return finish();
    }
    result.base.smile = smiled;
    // the model was kept away from this face: not run on what was made either
    const bool handPoints = allPointsGiven(options, file.filename().string());
    if (handPoints) {
        report.general.push_back({Severity::Note,
                                  "the made visemes are not looked at by dlib: the portrait's 68 "
                                  "points were all given (--points)"});
    }
    reportReview(reviewMadeVisemes(result.base, made, frame.face, luma(light.skin), iod,
                                   handPoints ? nullptr : &detector),
                 tables, report);
    return finish();
}

}  // namespace rosto::photo_builder
