#include "rosto/synth/image_base.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <system_error>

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

constexpr const char* kVoiceExpected =
    "voice: expected 'voice VARIANT [pitch N]' (an eSpeak NG variant such as f3: letters, digits, "
    "_ or -; pitch 0 to 100)";

// "voice VARIANT [pitch N]"
std::optional<PresenterVoice> parseVoiceFields(const std::vector<std::string_view>& fields) {
    const bool shape = fields.size() == 2 || (fields.size() == 4 && fields[2] == "pitch");
    const std::string variant = fields.size() > 1 ? std::string(fields[1]) : "";
    const bool named = isVoiceVariantName(variant);
    std::optional<int> pitch = -1;
    if (fields.size() == 4) {
        pitch = std::nullopt;
        int v = 0;
        const auto [end, ec] =
            std::from_chars(fields[3].data(), fields[3].data() + fields[3].size(), v);
        if (ec == std::errc() && end == fields[3].data() + fields[3].size() && v >= 0 && v <= 100) {
            pitch = v;
        }
    }
    if (!shape || !named || !pitch) {
        return std::nullopt;
    }
    return PresenterVoice{variant, *pitch};
}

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

std::optional<int> parseInt(std::string_view s) {
    int value = 0;
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (ec != std::errc() || ptr != s.data() + s.size()) {
        return std::nullopt;
    }
    return value;
}

std::optional<Point2> parsePoint(std::string_view s) {
    const auto comma = s.find(',');
    if (comma == std::string_view::npos) {
        return std::nullopt;
    }
    const auto number = [](std::string_view part) -> std::optional<double> {
        double v = 0;
        const auto [ptr, ec] = std::from_chars(part.data(), part.data() + part.size(), v);
        if (ec != std::errc() || ptr != part.data() + part.size() || !std::isfinite(v)) {
            return std::nullopt;
        }
        return v;
    };
    const auto x = number(s.substr(0, comma));
    const auto y = number(s.substr(comma + 1));
    if (!x || !y) {
        return std::nullopt;
    }
    return Point2{*x, *y};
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
    const std::string content =
        core::text::decodeTextFile(core::readFile(manifestPath), manifestName);

    std::vector<std::string> problems;
    const auto problem = [&](int line, const std::string& message) {
        problems.push_back(manifestName + ":" + std::to_string(line) + ": " + message);
    };

    ImageBase base;
    base.mouths.resize(tables.visemes().size());
    std::vector<bool> present(tables.visemes().size(), false);
    std::vector<std::string> mouthFile(tables.visemes().size());
    std::vector<int> mouthLine(tables.visemes().size(), 0);
    std::map<std::string, int> keyLine;
    std::string faceFile;
    std::string maskFile;
    std::string eyesFile;
    int cropW = 0;
    int cropH = 0;
    bool sawVersion = false;

    for (const auto& line : core::text::statementLines(content)) {
        // Whole-line comments only: free text (consent, source) may contain ';'.
        const std::string_view body = line.text;
        const auto fields = core::text::splitFields(body);
        const std::string key(fields[0]);
        const std::string rest(core::text::trim(body.substr(key.size())));
        if (!sawVersion) {
            if (key != "rosto-image-base" || fields.size() != 2) {
                throw core::InputError(manifestName, line.number,
                                       "expected 'rosto-image-base " +
                                           std::to_string(kImageBaseFormatVersion) +
                                           "' as the first line");
            }
            if (fields[1] != std::to_string(kImageBaseFormatVersion)) {
                throw core::InputError(manifestName, line.number,
                                       "unsupported image base format version '" +
                                           std::string(fields[1]) +
                                           "' (this program reads version " +
                                           std::to_string(kImageBaseFormatVersion) + ")");
            }
            sawVersion = true;
            continue;
        }
        if (key != "viseme") {
            if (keyLine.count(key)) {
                problem(line.number,
                        key + ": given twice (first at line " + std::to_string(keyLine[key]) + ")");
                continue;
            }
            keyLine[key] = line.number;
        }
        if (key == "presenter" || key == "source" || key == "consent") {
            if (rest.empty()) {
                problem(line.number, key + ": empty");
            }
            (key == "presenter" ? base.presenter
             : key == "source"  ? base.source
                                : base.consent) = rest;
        } else if (key == "face" || key == "mask") {
            if (fields.size() != 2) {
                problem(line.number, key + ": expected one file name");
            } else {
                (key == "face" ? faceFile : maskFile) = std::string(fields[1]);
            }
        } else if (key == "crop") {
            std::optional<int> v[4];
            for (size_t i = 0; i < 4 && i + 1 < fields.size(); ++i) {
                v[i] = parseInt(fields[i + 1]);
            }
            if (fields.size() != 5 || !v[0] || !v[1] || !v[2] || !v[3] || *v[2] <= 0 ||
                *v[3] <= 0) {
                problem(line.number,
                        "crop: expected 'crop X Y WIDTH HEIGHT' in whole pixels, size > 0");
            } else {
                base.cropX = *v[0];
                base.cropY = *v[1];
                cropW = *v[2];
                cropH = *v[3];
            }
        } else if (key == "eyes-closed") {
            const auto x = fields.size() == 4 ? parseInt(fields[2]) : std::nullopt;
            const auto y = fields.size() == 4 ? parseInt(fields[3]) : std::nullopt;
            if (!x || !y) {
                problem(line.number,
                        "eyes-closed: expected 'eyes-closed FILE X Y' (X Y: top-left on the face)");
            } else {
                eyesFile = std::string(fields[1]);
                base.eyesX = *x;
                base.eyesY = *y;
            }
        } else if (key == "voice") {
            if (const auto voice = parseVoiceFields(fields)) {
                base.voice = *voice;
            } else {
                problem(line.number, kVoiceExpected);
            }
        } else if (key == "anchors") {
            if (fields.size() - 1 > kMaxAnchors) {
                problem(line.number, "anchors: " + std::to_string(fields.size() - 1) +
                                         " names, at most " + std::to_string(kMaxAnchors));
                continue;
            }
            for (size_t i = 1; i < fields.size(); ++i) {
                base.anchorNames.emplace_back(fields[i]);
            }
        } else if (key == "viseme") {
            if (fields.size() < 3) {
                problem(line.number, "viseme: expected 'viseme NAME FILE X,Y...'");
                continue;
            }
            const auto id = tables.findViseme(fields[1]);
            if (!id) {
                problem(line.number, "viseme '" + std::string(fields[1]) +
                                         "': not a viseme of the phonetic tables");
                continue;
            }
            if (present[*id]) {
                problem(line.number, "viseme '" + std::string(fields[1]) +
                                         "': given twice (first at line " +
                                         std::to_string(mouthLine[*id]) + ")");
                continue;
            }
            present[*id] = true;
            mouthLine[*id] = line.number;
            mouthFile[*id] = std::string(fields[2]);
            for (size_t i = 3; i < fields.size(); ++i) {
                const auto p = parsePoint(fields[i]);
                if (!p) {
                    problem(line.number, "viseme '" + std::string(fields[1]) + "': anchor '" +
                                             std::string(fields[i]) + "' is not X,Y");
                } else {
                    base.mouths[*id].anchors.push_back(*p);
                }
            }
        } else {
            problem(line.number, "unknown field '" + key +
                                     "'; expected presenter, source, consent, voice, face, mask, "
                                     "crop, eyes-closed, anchors or viseme");
        }
    }
    if (!sawVersion) {
        throw core::InputError(manifestName, 0, "empty manifest");
    }
    for (const char* required :
         {"presenter", "source", "consent", "face", "mask", "crop", "anchors"}) {
        if (!keyLine.count(required)) {
            problems.push_back(manifestName + ": " + required + ": missing");
        }
    }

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
    base.face = loadImage(readPngRgba, faceFile, "face");
    base.mask = loadImage(readPngGrey, maskFile, "mask");
    if (!base.mask.pixels.empty() && (base.mask.width != cropW || base.mask.height != cropH)) {
        problems.push_back("mask (" + maskFile + "): image is " +
                           sizeText(base.mask.width, base.mask.height) +
                           ", expected the crop size " + sizeText(cropW, cropH));
    }
    base.eyesClosed = loadImage(readPngRgba, eyesFile, "eyes-closed");
    if (!base.eyesClosed.pixels.empty() && !base.face.pixels.empty() &&
        (base.eyesX < 0 || base.eyesY < 0 ||
         int64_t{base.eyesX} + base.eyesClosed.width > base.face.width ||
         int64_t{base.eyesY} + base.eyesClosed.height > base.face.height)) {
        problems.push_back("eyes-closed (" + eyesFile +
                           "): " + sizeText(base.eyesClosed.width, base.eyesClosed.height) +
                           " at (" + std::to_string(base.eyesX) + ", " +
                           std::to_string(base.eyesY) + ") does not fit inside the face");
    }
    for (VisemeId v = 0; v < static_cast<VisemeId>(present.size()); ++v) {
        if (present[v]) {
            base.mouths[v].image =
                loadImage(readPngRgba, mouthFile[v], "viseme '" + tables.visemes()[v].name + "'");
        }
    }
    checkBase(
        base, tables, cropW, cropH, present, [&](VisemeId v) { return mouthFile[v]; }, problems);

    if (!problems.empty()) {
        std::string message = "invalid image base (" + std::to_string(problems.size()) +
                              " problem" + (problems.size() == 1 ? "" : "s") + "):";
        for (const auto& p : problems) {
            message += "\n  " + p;
        }
        throw core::InputError(dir.string(), 0, message);
    }
    return base;
}

bool isVoiceVariantName(std::string_view name) {
    return !name.empty() && name.size() <= 32 && std::all_of(name.begin(), name.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
    });
}

PresenterVoice loadPresenterVoice(const std::filesystem::path& dir) {
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) {
        throw core::InputError(dir.string(), 0, "image base folder not found");
    }
    const auto manifestPath = dir / kManifestName;
    const std::string name = manifestPath.string();
    const std::string content = core::text::decodeTextFile(core::readFile(manifestPath), name);
    for (const auto& line : core::text::statementLines(content)) {
        const auto fields = core::text::splitFields(line.text);
        if (fields[0] == "voice") {
            const auto voice = parseVoiceFields(fields);
            if (!voice) {
                throw core::InputError(name, line.number, kVoiceExpected);
            }
            return *voice;
        }
    }
    return {};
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
                    std::to_string(base.eyesY) + "\n")
      << "anchors  ";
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
