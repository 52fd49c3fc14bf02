#include "rosto/synth/image_base.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <system_error>

#include "manifest.hpp"
#include "rosto/core/error.hpp"
#include "rosto/core/file_io.hpp"
#include "rosto/core/text.hpp"
#include "rosto/synth/png_io.hpp"
#include "rosto/synth/rbf_warp.hpp"

namespace rosto::synth {

size_t ImageBase::memoryBytes() const {
    size_t bytes = face.pixels.size() + mask.pixels.size() + eyesClosed.pixels.size();
    for (const auto& m : mouths) {
        bytes += m.image.pixels.size() + m.anchors.size() * sizeof(Point2);
    }
    return bytes;
}

namespace {

std::string sizeText(int w, int h) {
    return std::to_string(w) + "x" + std::to_string(h);
}

std::string pointText(Point2 p) {
    std::string text("(");
    return text.append(core::text::formatMs(p.x))
        .append(", ")
        .append(core::text::formatMs(p.y))
        .append(")");
}

// A file the manifest names, as a path that stays inside the base's folder: a relative name
// without "..", and no symbolic link leading out. A base copied from elsewhere must not make the
// program open /etc/passwd or a file beside the folder.
std::filesystem::path insideFolder(const std::filesystem::path& dir, const std::string& file) {
    const std::filesystem::path name(file);
    const auto refuse = [&](const std::string& why) {
        throw core::InputError(core::text::echoed(file), 0,
                               why + "; expected a file name inside the image base's folder");
    };
    if (name.is_absolute() || name.has_root_name() || name.has_root_directory()) {
        refuse("an absolute path");
    }
    for (const auto& part : name) {
        if (part == "..") {
            refuse("a path through '..'");
        }
    }
    const std::filesystem::path path = dir / name;
    std::error_code ec;
    const auto folder = std::filesystem::canonical(dir, ec);
    const auto target = std::filesystem::weakly_canonical(path, ec);
    if (!ec && !folder.empty()) {
        const auto [end, _] =
            std::mismatch(folder.begin(), folder.end(), target.begin(), target.end());
        if (end != folder.end()) {
            refuse("a link that leads out of the folder");
        }
    }
    if (std::filesystem::is_directory(path, ec)) {
        throw core::InputError(path.string(), 0, "is a folder, expected a PNG image");
    }
    return path;
}

// Semantic checks shared by the loader and the writer, against a crop of w x h (the loader's
// comes from the manifest, before the mask is known good). `where(v)` names viseme v's source.
template <typename Where>
void checkBase(const ImageBase& base, const PhoneticTables& tables, int w, int h,
               const std::vector<bool>& present, Where where, std::vector<std::string>& problems) {
    if (base.anchorNames.size() < 3) {
        problems.push_back("anchors: at least 3 anchor names are needed, found " +
                           std::to_string(base.anchorNames.size()));
    }
    if (base.smile) {
        for (const double v : {base.smile->out, base.smile->up, base.smile->lids}) {
            if (!(v >= 0 && v <= kMaxSmileShift)) {
                problems.push_back("smile: each shift 0-" + std::to_string(kMaxSmileShift) +
                                   " of the distance between the eyes, found " + std::to_string(v));
                break;
            }
        }
    }
    if (w <= 0 || h <= 0) {
        problems.push_back("crop: width and height must be positive");
        return;
    }
    // in 64 bits: the manifest's numbers are any int
    if (base.face.width > 0 &&
        (base.cropX < 0 || base.cropY < 0 || int64_t{base.cropX} + w > base.face.width ||
         int64_t{base.cropY} + h > base.face.height)) {
        problems.push_back("crop: " + sizeText(w, h) + " at (" + std::to_string(base.cropX) + ", " +
                           std::to_string(base.cropY) + ") does not fit inside the " +
                           sizeText(base.face.width, base.face.height) + " face");
    }
    for (VisemeId v = 0; v < static_cast<VisemeId>(tables.visemes().size()); ++v) {
        const std::string name = "viseme '" + tables.visemes()[v].name + "'";
        if (!present[v]) {
            problems.push_back(name + ": missing (every viseme of the tables needs one image)");
            continue;
        }
        const MouthImage& m = base.mouths[v];
        if (m.image.width > 0 && (m.image.width != w || m.image.height != h)) {
            problems.push_back(name + " (" + where(v) + "): image is " +
                               sizeText(m.image.width, m.image.height) +
                               ", expected the crop size " + sizeText(w, h));
        }
        if (m.anchors.size() != base.anchorNames.size()) {
            problems.push_back(name + ": " + std::to_string(m.anchors.size()) +
                               " anchors, expected " + std::to_string(base.anchorNames.size()));
            continue;
        }
        for (size_t a = 0; a < m.anchors.size(); ++a) {
            const Point2 p = m.anchors[a];
            if (p.x < 0 || p.y < 0 || p.x > w - 1 || p.y > h - 1) {
                problems.push_back(name + ": anchor " + base.anchorNames[a] + " at " +
                                   pointText(p) + " is outside the " + sizeText(w, h) + " crop");
            }
        }
        if (m.anchors.size() >= 3 && !RbfWarp::fit(m.anchors, m.anchors)) {
            problems.push_back(name +
                               ": anchors are degenerate (two at one place, or all on one line)");
        }
    }
}

// The images the manifest names, each checked against what the manifest says of it; a problem
// for each that cannot be read or does not fit.
void loadImages(const std::filesystem::path& dir, const PhoneticTables& tables, Manifest& m,
                std::vector<std::string>& problems) {
    const auto loadImage = [&](auto reader, const std::string& file, const std::string& field) {
        using Image = decltype(reader(std::filesystem::path()));
        if (file.empty()) {
            return Image();
        }
        try {
            return reader(insideFolder(dir, file));
        } catch (const core::InputError& e) {
            problems.push_back(field + ": " + e.what());
            return Image();
        }
    };
    ImageBase& base = m.base;
    base.face = loadImage(readPngRgba, m.faceFile, "face");
    base.mask = loadImage(readPngGrey, m.maskFile, "mask");
    if (!base.mask.pixels.empty() && (base.mask.width != m.cropW || base.mask.height != m.cropH)) {
        problems.push_back("mask (" + m.maskFile + "): image is " +
                           sizeText(base.mask.width, base.mask.height) +
                           ", expected the crop size " + sizeText(m.cropW, m.cropH));
    }
    base.eyesClosed = loadImage(readPngRgba, m.eyesFile, "eyes-closed");
    if (!base.eyesClosed.pixels.empty() && !base.face.pixels.empty() &&
        (base.eyesX < 0 || base.eyesY < 0 ||
         int64_t{base.eyesX} + base.eyesClosed.width > base.face.width ||
         int64_t{base.eyesY} + base.eyesClosed.height > base.face.height)) {
        problems.push_back("eyes-closed (" + m.eyesFile +
                           "): " + sizeText(base.eyesClosed.width, base.eyesClosed.height) +
                           " at (" + std::to_string(base.eyesX) + ", " +
                           std::to_string(base.eyesY) + ") does not fit inside the face");
    }
    for (VisemeId v = 0; v < static_cast<VisemeId>(m.present.size()); ++v) {
        if (m.present[v]) {
            base.mouths[v].image =
                loadImage(readPngRgba, m.mouthFile[v], "viseme '" + tables.visemes()[v].name + "'");
        }
    }
}

}  // namespace

std::vector<std::string> validateImageBase(const ImageBase& base, const PhoneticTables& tables) {
    std::vector<std::string> problems;
    if (base.mouths.size() != tables.visemes().size()) {
        problems.push_back("base has " + std::to_string(base.mouths.size()) +
                           " mouth images, the tables have " +
                           std::to_string(tables.visemes().size()) + " visemes");
        return problems;
    }
    if (base.mask.pixels.empty()) {
        problems.push_back("mask: missing");
    }
    checkBase(
        base, tables, base.cropWidth(), base.cropHeight(),
        std::vector<bool>(base.mouths.size(), true),
        [](VisemeId v) { return "image " + std::to_string(v + 1); }, problems);
    return problems;
}

ImageBase loadImageBase(const std::filesystem::path& dir, const PhoneticTables& tables) {
    const auto manifestPath = dir / kManifestName;
    const std::string manifestName = manifestPath.string();
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) {
        throw core::InputError(dir.string(), 0, "image base folder not found");
    }
    if (!std::filesystem::exists(manifestPath, ec)) {
        throw core::InputError(manifestName, 0, "cannot open the image base manifest");
    }
    std::vector<std::string> problems;
    Manifest m =
        readManifest(core::text::decodeTextFile(core::readFile(manifestPath), manifestName),
                     manifestName, tables, problems);
    loadImages(dir, tables, m, problems);
    ImageBase& base = m.base;
    checkBase(
        base, tables, m.cropW, m.cropH, m.present, [&](VisemeId v) { return m.mouthFile[v]; },
        problems);
    if (!problems.empty()) {
        std::string message = "invalid image base (" + std::to_string(problems.size()) +
                              " problem" + (problems.size() == 1 ? "" : "s") + "):";
        for (const auto& p : problems) {
            message += "\n  " + p;
        }
        throw core::InputError(dir.string(), 0, message);
    }
    return std::move(base);
}

void saveImageBase(const ImageBase& base, const PhoneticTables& tables,
                   const std::filesystem::path& dir) {
    if (const auto problems = validateImageBase(base, tables); !problems.empty()) {
        throw std::invalid_argument("refusing to save an invalid image base: " + problems.front());
    }
    std::error_code ec;
    if (std::filesystem::exists(dir, ec) && !std::filesystem::is_empty(dir, ec)) {
        throw core::InputError(dir.string(), 0, "folder is not empty; refusing to overwrite");
    }
    std::filesystem::create_directories(dir / "visemes");
    writePng(dir / "face.png", base.face);
    writePng(dir / "mask.png", base.mask);
    if (!base.eyesClosed.pixels.empty()) {
        writePng(dir / "eyes-closed.png", base.eyesClosed);
    }

    std::ostringstream m;
    m << "rosto-image-base " << kImageBaseFormatVersion << "\n"
      << "; Rosto image base: see docs/image-base.md\n"
      << "presenter " << base.presenter << "\n"
      << "source    " << base.source << "\n"
      << "consent   " << base.consent << "\n"
      << (base.voice.variant.empty()
              ? std::string()
              : "voice     " + base.voice.variant +
                    (base.voice.pitch >= 0 ? " pitch " + std::to_string(base.voice.pitch) : "") +
                    "\n")
      << "face      face.png\n"
      << "mask      mask.png\n"
      << "crop      " << base.cropX << " " << base.cropY << " " << base.cropWidth() << " "
      << base.cropHeight() << "\n"
      << (base.eyesClosed.pixels.empty()
              ? std::string()
              : "eyes-closed eyes-closed.png " + std::to_string(base.eyesX) + " " +
                    std::to_string(base.eyesY) + "\n");
    if (base.smile) {
        char line[96];
        std::snprintf(line, sizeof line, "smile     %.4f %.4f %.4f\n", base.smile->out,
                      base.smile->up, base.smile->lids);
        m << line;
    }
    m << "anchors  ";
    for (const auto& name : base.anchorNames) {
        m << " " << name;
    }
    m << "\n\n; viseme NAME FILE, then one X,Y per anchor in crop pixels\n";
    for (VisemeId v = 0; v < static_cast<VisemeId>(tables.visemes().size()); ++v) {
        char file[32];
        std::snprintf(file, sizeof file, "visemes/%02d.png", tables.visemes()[v].index);
        writePng(dir / file, base.mouths[v].image);
        m << "viseme " << tables.visemes()[v].name << " " << file;
        for (const auto& p : base.mouths[v].anchors) {
            m << " " << core::text::formatMs(p.x) << "," << core::text::formatMs(p.y);
        }
        m << "\n";
    }
    core::writeFileAtomically(dir / kManifestName, m.str());
}

}  // namespace rosto::synth
