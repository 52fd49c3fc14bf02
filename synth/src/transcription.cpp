#include "rosto/synth/transcription.hpp"

#include <fstream>
#include <iostream>
#include <iterator>
#include <sstream>
#include <system_error>

#include "rosto/synth/error.hpp"
#include "rosto/synth/text.hpp"

namespace rosto {

std::string displayName(const std::string& path) {
    return path == "-" ? "<stdin>" : path;
}

std::string readInputFile(const std::string& path) {
    if (path == "-") {
        return std::string(std::istreambuf_iterator<char>(std::cin),
                           std::istreambuf_iterator<char>());
    }
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
        throw InputError(path, 0, "is a directory, expected a file");
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        throw InputError(path, 0, "cannot open file (does it exist and is it readable?)");
    }
    std::ostringstream bytes;
    bytes << in.rdbuf();
    if (in.bad()) {
        throw InputError(path, 0, "read error");
    }
    return bytes.str();
}

Transcription parsePlainPhones(std::string_view content, const std::string& source) {
    const std::string decoded = text::decodeTextFile(content, source);
    Transcription t;
    t.source = source;
    double clock = 0;
    for (const auto& line : text::splitLines(decoded)) {
        const auto fields = text::splitFields(line.text);
        if (fields.empty()) {
            continue;
        }
        if (fields.size() != 2) {
            throw InputError(source, line.number,
                             "expected 'PHONE DURATION_MS' (two fields), found " +
                                 std::to_string(fields.size()) + " field" +
                                 (fields.size() == 1 ? "" : "s") + ": '" +
                                 std::string(text::trim(line.text)) + "'");
        }
        const auto duration = text::parseDecimal(fields[1]);
        if (!duration) {
            std::string hint;
            if (fields[1].find(',') != std::string_view::npos) {
                hint = " (use a point as decimal separator, not a comma)";
            } else if (!fields[1].empty() && fields[1][0] == '-') {
                hint = " (durations must be >= 0)";
            }
            throw InputError(source, line.number,
                             "bad duration '" + std::string(fields[1]) +
                                 "': expected milliseconds as a number >= 0 like 85 or 85.5" +
                                 hint);
        }
        t.phones.push_back({std::string(fields[0]), clock, *duration, line.number});
        clock += *duration;
    }
    if (t.phones.empty()) {
        throw InputError(source, 0, "no phones: expected lines of 'PHONE DURATION_MS'");
    }
    return t;
}

}  // namespace rosto
