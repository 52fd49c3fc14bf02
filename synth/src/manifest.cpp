#include "manifest.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <system_error>

#include "rosto/core/error.hpp"
#include "rosto/core/text.hpp"

namespace rosto::synth {

namespace {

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

// One manifest, line by line: each key to its reader.
class ManifestReader {
  public:
    ManifestReader(const std::string& name, const PhoneticTables& tables,
                   std::vector<std::string>& problems)
        : name_(name), tables_(tables), problems_(problems) {
        m_.base.mouths.resize(tables.visemes().size());
        m_.present.assign(tables.visemes().size(), false);
        m_.mouthFile.resize(tables.visemes().size());
        mouthLine_.assign(tables.visemes().size(), 0);
    }

    void read(std::string_view content) {
        for (const auto& line : core::text::statementLines(content)) {
            // Whole-line comments only: free text (consent, source) may contain ';'.
            const std::string_view body = line.text;
            const auto fields = core::text::splitFields(body);
            const std::string key(fields[0]);
            if (!sawVersion_) {
                readVersion(key, fields, line.number);
                continue;
            }
            if (key != "viseme") {
                if (keyLine_.count(key)) {
                    problem(line.number, key + ": given twice (first at line " +
                                             std::to_string(keyLine_[key]) + ")");
                    continue;
                }
                keyLine_[key] = line.number;
            }
            readField(key, fields, std::string(core::text::trim(body.substr(key.size()))),
                      line.number);
        }
        if (!sawVersion_) {
            throw core::InputError(name_, 0, "empty manifest");
        }
        for (const char* required :
             {"presenter", "source", "consent", "face", "mask", "crop", "anchors"}) {
            if (!keyLine_.count(required)) {
                problems_.push_back(name_ + ": " + required + ": missing");
            }
        }
    }

    Manifest& manifest() { return m_; }

  private:
    using Fields = std::vector<std::string_view>;

    void problem(int line, const std::string& message) {
        problems_.push_back(name_ + ":" + std::to_string(line) + ": " + message);
    }

    void readVersion(const std::string& key, const Fields& fields, int line) {
        if (key != "rosto-image-base" || fields.size() != 2) {
            throw core::InputError(name_, line,
                                   "expected 'rosto-image-base " +
                                       std::to_string(kImageBaseFormatVersion) +
                                       "' as the first line");
        }
        if (fields[1] != std::to_string(kImageBaseFormatVersion)) {
            throw core::InputError(name_, line,
                                   "unsupported image base format version '" +
                                       std::string(fields[1]) + "' (this program reads version " +
                                       std::to_string(kImageBaseFormatVersion) + ")");
        }
        sawVersion_ = true;
    }

    void readField(const std::string& key, const Fields& fields, const std::string& rest,
                   int line) {
        ImageBase& base = m_.base;
        if (key == "presenter" || key == "source" || key == "consent") {
            if (rest.empty()) {
                problem(line, key + ": empty");
            }
            (key == "presenter" ? base.presenter
             : key == "source"  ? base.source
                                : base.consent) = rest;
        } else if (key == "face" || key == "mask") {
            if (fields.size() != 2) {
                problem(line, key + ": expected one file name");
            } else {
                (key == "face" ? m_.faceFile : m_.maskFile) = std::string(fields[1]);
            }
        } else if (key == "crop") {
            readCrop(fields, line);
        } else if (key == "eyes-closed") {
            readEyesClosed(fields, line);
        } else if (key == "smile") {
            readSmile(fields, line);
        } else if (key == "voice") {
            if (const auto voice = parseVoiceFields(fields)) {
                base.voice = *voice;
            } else {
                problem(line, kVoiceExpected);
            }
        } else if (key == "anchors") {
            if (fields.size() - 1 > kMaxAnchors) {
                problem(line, "anchors: " + std::to_string(fields.size() - 1) + " names, at most " +
                                  std::to_string(kMaxAnchors));
                return;
            }
            for (size_t i = 1; i < fields.size(); ++i) {
                base.anchorNames.emplace_back(fields[i]);
            }
        } else if (key == "viseme") {
            readViseme(fields, line);
        } else {
            problem(line, "unknown field '" + key +
                              "'; expected presenter, source, consent, voice, face, mask, "
                              "crop, eyes-closed, smile, anchors or viseme");
        }
    }

    void readCrop(const Fields& fields, int line) {
        std::optional<int> v[4];
        for (size_t i = 0; i < 4 && i + 1 < fields.size(); ++i) {
            v[i] = parseInt(fields[i + 1]);
        }
        if (fields.size() != 5 || !v[0] || !v[1] || !v[2] || !v[3] || *v[2] <= 0 || *v[3] <= 0) {
            problem(line, "crop: expected 'crop X Y WIDTH HEIGHT' in whole pixels, size > 0");
            return;
        }
        m_.base.cropX = *v[0];
        m_.base.cropY = *v[1];
        m_.cropW = *v[2];
        m_.cropH = *v[3];
    }

    void readEyesClosed(const Fields& fields, int line) {
        const auto x = fields.size() == 4 ? parseInt(fields[2]) : std::nullopt;
        const auto y = fields.size() == 4 ? parseInt(fields[3]) : std::nullopt;
        if (!x || !y) {
            problem(line,
                    "eyes-closed: expected 'eyes-closed FILE X Y' (X Y: top-left on the face)");
            return;
        }
        m_.eyesFile = std::string(fields[1]);
        m_.base.eyesX = *x;
        m_.base.eyesY = *y;
    }

    void readSmile(const Fields& fields, int line) {
        double v[3] = {0, 0, 0};
        bool ok = fields.size() == 4;
        for (size_t i = 0; ok && i < 3; ++i) {
            const std::string_view f = fields[i + 1];
            const auto [ptr, ec] = std::from_chars(f.data(), f.data() + f.size(), v[i]);
            ok = ec == std::errc() && ptr == f.data() + f.size() && std::isfinite(v[i]) &&
                 v[i] >= 0 && v[i] <= kMaxSmileShift;
        }
        if (!ok) {
            char bound[16];
            std::snprintf(bound, sizeof bound, "%.2f", kMaxSmileShift);
            problem(line, std::string("smile: expected 'smile OUT UP LIDS', each 0-") + bound +
                              " of the distance between the eyes");
            return;
        }
        m_.base.smile = SmileShape{v[0], v[1], v[2]};
    }

    void readViseme(const Fields& fields, int line) {
        if (fields.size() < 3) {
            problem(line, "viseme: expected 'viseme NAME FILE X,Y...'");
            return;
        }
        const auto id = tables_.findViseme(fields[1]);
        if (!id) {
            problem(line,
                    "viseme '" + std::string(fields[1]) + "': not a viseme of the phonetic tables");
            return;
        }
        if (m_.present[*id]) {
            problem(line, "viseme '" + std::string(fields[1]) + "': given twice (first at line " +
                              std::to_string(mouthLine_[*id]) + ")");
            return;
        }
        m_.present[*id] = true;
        mouthLine_[*id] = line;
        m_.mouthFile[*id] = std::string(fields[2]);
        for (size_t i = 3; i < fields.size(); ++i) {
            const auto p = parsePoint(fields[i]);
            if (!p) {
                problem(line, "viseme '" + std::string(fields[1]) + "': anchor '" +
                                  std::string(fields[i]) + "' is not X,Y");
            } else {
                m_.base.mouths[*id].anchors.push_back(*p);
            }
        }
    }

    const std::string& name_;
    const PhoneticTables& tables_;
    std::vector<std::string>& problems_;
    Manifest m_;
    std::vector<int> mouthLine_;
    std::map<std::string, int> keyLine_;
    bool sawVersion_ = false;
};

}  // namespace

Manifest readManifest(std::string_view content, const std::string& manifestName,
                      const PhoneticTables& tables, std::vector<std::string>& problems) {
    ManifestReader reader(manifestName, tables, problems);
    reader.read(content);
    return std::move(reader.manifest());
}

}  // namespace rosto::synth
