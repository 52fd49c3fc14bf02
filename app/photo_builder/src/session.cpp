// The session folder and the hand-marked points file.

#include "rosto/photo_builder/session.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <system_error>

#include "rosto/core/error.hpp"
#include "rosto/core/file_io.hpp"
#include "rosto/core/text.hpp"

namespace rosto::photo_builder {

namespace {

constexpr size_t kMaxFolderEntries = 2000;
constexpr size_t kMaxPointsFileBytes = 8u << 20;
constexpr size_t kMaxMarkedPhotos = 1000;

bool isPhotoExtension(const std::filesystem::path& file) {
    const std::string ext = core::text::lowerAscii(file.extension().string());
    return ext == ".jpg" || ext == ".jpeg" || ext == ".png";
}

std::optional<synth::VisemeId> visemeNamed(const std::string& lower,
                                           const synth::PhoneticTables& tables) {
    if (lower == "rest" || lower == "repouso") {
        return tables.restViseme();
    }
    if (core::text::isDigits(lower) && lower.size() <= 3) {
        const int index = std::stoi(lower);
        for (synth::VisemeId v = 0; v < static_cast<synth::VisemeId>(tables.visemes().size());
             ++v) {
            if (tables.visemes()[v].index == index) {
                return v;
            }
        }
        return std::nullopt;
    }
    return tables.findViseme(lower);
}

// The slot of `session` a name (a file's stem, or a manifest's first field) fills, and what the
// report calls it; null when the name says nothing.
std::pair<std::filesystem::path*, std::string> slotFor(std::string_view name, PhotoSession& session,
                                                       const synth::PhoneticTables& tables) {
    const std::string lower = core::text::lowerAscii(std::string(name));
    if (lower == "base") {
        return {&session.base, "the base face"};
    }
    if (lower == "eyes-closed" || lower == "olhos-fechados") {
        return {&session.eyesClosed, "the eyes-closed photo"};
    }
    if (lower == "smile" || lower == "sorriso") {
        return {&session.smile, "the smile photo"};
    }
    if (const auto v = visemeNamed(lower, tables)) {
        return {&session.visemes[static_cast<size_t>(*v)], "viseme " + visemeLabel(tables, *v)};
    }
    return {nullptr, ""};
}

}  // namespace

std::string visemeLabel(const synth::PhoneticTables& tables, synth::VisemeId v) {
    char number[8];
    std::snprintf(number, sizeof number, "%02d", tables.visemes()[v].index);
    return std::string(number) + " <" + tables.visemes()[v].name + ">";
}

namespace {

// The photos put in their slots (base, eyes closed, each viseme), every problem kept.
struct SessionFiller {
    PhotoSession& session;
    const synth::PhoneticTables& tables;
    std::vector<std::string> problems;

    // False when `name` names no slot.
    bool assign(std::string_view name, const std::filesystem::path& file,
                const std::string& where) {
        const auto [slot, label] = slotFor(name, session, tables);
        if (slot == nullptr) {
            return false;
        }
        if (!slot->empty()) {
            problems.push_back(where + ": " + label + " is given twice: " +
                               slot->filename().string() + " and " + file.filename().string());
        } else {
            *slot = file;
        }
        return true;
    }

    // photos.txt: "base FILE", "eyes-closed FILE" or "VISEME FILE" lines.
    void readManifest(const std::filesystem::path& dir, const std::filesystem::path& manifest) {
        std::error_code ec;
        const std::string name = manifest.string();
        const std::string content = core::text::decodeTextFile(core::readFile(manifest), name);
        for (const auto& line : core::text::statementLines(content)) {
            const auto fields = core::text::splitFields(line.text);
            const std::string where = name + ":" + std::to_string(line.number);
            if (fields.size() != 2) {
                problems.push_back(where +
                                   ": expected 'base FILE', 'eyes-closed FILE', 'smile FILE' or "
                                   "'VISEME FILE' (VISEME a number 1-34 or a viseme name)");
                continue;
            }
            const std::filesystem::path file = dir / std::string(fields[1]);
            if (!std::filesystem::is_regular_file(file, ec)) {
                problems.push_back(where + ": " + std::string(fields[1]) + ": no such photo");
                continue;
            }
            if (!assign(fields[0], file, where)) {
                problems.push_back(
                    where + ": '" + std::string(fields[0]) +
                    "' is neither base, eyes-closed, smile, a number 1-34 nor a viseme name");
            }
        }
    }

    // Without photos.txt: the files named base, olhos-fechados, 01-34 or a viseme's name.
    void readFolder(const std::filesystem::path& dir) {
        std::error_code ec;
        std::vector<std::filesystem::path> files;
        for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
            if (files.size() >= kMaxFolderEntries) {
                throw core::InputError(dir.string(), 0,
                                       "more than " + std::to_string(kMaxFolderEntries) +
                                           " files: a photo session has 35");
            }
            if (entry.is_regular_file(ec) && entry.path().filename().string()[0] != '.') {
                files.push_back(entry.path());
            }
        }
        std::sort(files.begin(), files.end());  // the same report whatever the file system's order
        for (const auto& file : files) {
            if (!isPhotoExtension(file)) {
                session.notUsed.push_back(file.filename().string() +
                                          ": not a photo (JPEG or PNG expected)");
            } else if (!assign(file.stem().string(), file, dir.string())) {
                session.notUsed.push_back(file.filename().string() +
                                          ": the name is neither base, eyes-closed, smile, a "
                                          "number 1-34 nor a viseme name");
            }
        }
    }

    // A problem for the base face or any viseme without a photo.
    void checkComplete(const std::filesystem::path& dir) {
        if (session.base.empty()) {
            problems.push_back(dir.string() +
                               ": no base face (base.jpg or base.png: neutral, mouth closed)");
        }
        std::string missing;
        int missingCount = 0;
        for (synth::VisemeId v = 0; v < static_cast<synth::VisemeId>(session.visemes.size()); ++v) {
            if (session.visemes[v].empty()) {
                missing += (missingCount++ ? ", " : "") + visemeLabel(tables, v);
            }
        }
        if (missingCount > 0) {
            problems.push_back(dir.string() + ": " + std::to_string(missingCount) + " viseme" +
                               (missingCount == 1 ? " has" : "s have") + " no photo: " + missing);
        }
    }
};

}  // namespace

PhotoSession readSession(const std::filesystem::path& dir, const synth::PhoneticTables& tables) {
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) {
        throw core::InputError(dir.string(), 0, "photo folder not found");
    }
    PhotoSession session;
    session.dir = dir;
    session.visemes.resize(tables.visemes().size());
    SessionFiller filler{session, tables, {}};
    const auto manifest = dir / kSessionManifest;
    if (std::filesystem::exists(manifest, ec)) {
        filler.readManifest(dir, manifest);
    } else {
        filler.readFolder(dir);
    }
    filler.checkComplete(dir);
    if (!filler.problems.empty()) {
        std::string message = "the photo session is incomplete:";
        for (const auto& p : filler.problems) {
            message += "\n  " + p;
        }
        throw core::InputError(message);
    }
    return session;
}

HandPoints readHandPoints(const std::filesystem::path& file) {
    const std::string name = file.string();
    const std::string content =
        core::text::decodeTextFile(core::readFile(file, kMaxPointsFileBytes), name);
    HandPoints points;
    for (const auto& line : core::text::statementLines(content)) {
        const auto fields = core::text::splitFields(line.text);
        if (fields.size() == 4 && fields[0] == "file" && fields[1] == "point") {
            continue;  // the header `rosto landmarks` prints
        }
        const auto fail = [&](const std::string& what) {
            throw core::InputError(name, line.number, what);
        };
        if (fields.size() != 4) {
            fail("expected 'file<TAB>point<TAB>x<TAB>y' (the rosto landmarks format)");
        }
        int point = 0;
        const auto [end, ec] =
            std::from_chars(fields[1].data(), fields[1].data() + fields[1].size(), point);
        if (ec != std::errc() || end != fields[1].data() + fields[1].size() || point < 1 ||
            point > kLandmarks) {
            fail("point '" + std::string(fields[1]) + "': expected a number from 1 to 68");
        }
        double xy[2] = {0, 0};
        for (int i = 0; i < 2; ++i) {
            const std::string_view f = fields[static_cast<size_t>(2 + i)];
            const auto [e, err] = std::from_chars(f.data(), f.data() + f.size(), xy[i]);
            if (err != std::errc() || e != f.data() + f.size() || !std::isfinite(xy[i]) ||
                std::abs(xy[i]) > 100000) {
                fail(std::string(i == 0 ? "x" : "y") + " '" + std::string(f) +
                     "': expected a pixel coordinate");
            }
        }
        const std::string photo = std::filesystem::path(std::string(fields[0])).filename().string();
        if (points.size() >= kMaxMarkedPhotos && !points.count(photo)) {
            fail("points for more than " + std::to_string(kMaxMarkedPhotos) +
                 " photos: a session has 36");
        }
        auto& slot = points[photo][static_cast<size_t>(point - 1)];
        if (slot) {
            fail(photo + ": point " + std::to_string(point) + " is given twice");
        }
        slot = synth::Point2{xy[0], xy[1]};
    }
    return points;
}

}  // namespace rosto::photo_builder
