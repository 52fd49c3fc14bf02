// The build report: a text for the terminal and the operator's records, and a one-page HTML with
// the photos' thumbnails and what was taken from each, registered.

#include <cstdio>
#include <sstream>

#include "html.hpp"
#include "rosto/photo_builder/base_builder.hpp"
#include "rosto/synth/png_io.hpp"
#include "rosto/ui/photo.hpp"

namespace rosto::photo_builder {

namespace {

const char* severityName(Severity s) {
    return s == Severity::Error ? "ERROR" : s == Severity::Warning ? "WARNING" : "note";
}

std::string summary(const BuildReport& r) {
    const int errors = r.count(Severity::Error);
    const int warnings = r.count(Severity::Warning);
    char text[160];
    std::snprintf(text, sizeof text, "%s; %d error%s, %d warning%s, %d note%s; %.1f s",
                  r.failed() ? "NOT BUILT" : "built", errors, errors == 1 ? "" : "s", warnings,
                  warnings == 1 ? "" : "s", r.count(Severity::Note),
                  r.count(Severity::Note) == 1 ? "" : "s", r.seconds);
    return text;
}

struct Row {
    std::string size, pose, residual, gain, sharpness;
};

Row rowOf(const PhotoReport& p, bool isBase) {
    char buffer[96];
    Row row;
    row.size = p.width > 0 ? std::to_string(p.width) + "x" + std::to_string(p.height) : "-";
    if (p.faces > 0 || p.handPoints) {
        std::snprintf(buffer, sizeof buffer, "%+.0f° %+.0f°", p.pose.yawDegrees,
                      p.pose.rollDegrees);
        row.pose = buffer;
    } else {
        row.pose = "-";
    }
    if (p.registered) {
        std::snprintf(buffer, sizeof buffer, "%.2f / %.2f", p.residualMeanPx, p.residualMaxPx);
        row.residual = buffer;
    } else {
        row.residual = isBase ? "(reference)" : "-";
    }
    if (!isBase && p.registered) {
        std::snprintf(buffer, sizeof buffer, "%.2f %.2f %.2f", p.gain[0], p.gain[1], p.gain[2]);
        row.gain = buffer;
    } else {
        row.gain = "-";
    }
    std::snprintf(buffer, sizeof buffer, "%.0f", p.sharpness);
    row.sharpness = p.sharpness > 0 ? buffer : "-";
    return row;
}

}  // namespace

std::string reportText(const BuildReport& r) {
    std::ostringstream out;
    out << "rosto build-base report\n"
        << "presenter: " << r.presenter << "\n"
        << "consent:   " << r.consent << "\n"
        << "source:    " << r.source << "\n"
        << (r.fromPortrait
                ? "portrait:  " + r.sessionDir +
                      " (one photo: the visemes and the blink are made from it)"
                : "photos:    " + r.sessionDir + " (" + std::to_string(r.photos.size()) + ")")
        << "\n"
        << "result:    " << summary(r) << "\n\n";
    const auto listFindings = [&](Severity wanted) {
        for (const auto& f : r.general) {
            if (f.severity == wanted) {
                out << "  " << severityName(f.severity) << "  " << f.text << "\n";
            }
        }
        for (const auto& p : r.photos) {
            for (const auto& f : p.findings) {
                if (f.severity == wanted) {
                    out << "  " << severityName(f.severity) << "  " << p.file << " (" << p.role
                        << "): " << f.text << "\n";
                }
            }
        }
    };
    if (r.count(Severity::Error) + r.count(Severity::Warning) > 0) {
        out << "to look at:\n";
        listFindings(Severity::Error);
        listFindings(Severity::Warning);
        out << "\n";
    }
    if (r.count(Severity::Note) > 0) {
        out << "notes:\n";
        listFindings(Severity::Note);
        out << "\n";
    }
    out << "file\trole\tsize\texif\tfaces\tpoints\tyaw roll\tresidual mean/max px\tgain R G B"
           "\tsharpness\n";
    for (size_t i = 0; i < r.photos.size(); ++i) {
        const PhotoReport& p = r.photos[i];
        const Row row = rowOf(p, i == 0);
        out << p.file << '\t' << p.role << '\t' << row.size << '\t' << p.exifOrientation << '\t'
            << p.faces << '\t'
            << (p.handPoints  ? "hand"
                : p.faces > 0 ? "dlib"
                              : "-")
            << '\t' << row.pose << '\t' << row.residual << '\t' << row.gain << '\t' << row.sharpness
            << '\n';
    }
    return out.str();
}

std::string reportHtml(const BuildReport& r, const synth::ImageBase& base,
                       const synth::PhoneticTables& tables) {
    std::ostringstream out;
    out << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
           "<title>Build report — "
        << html::escape(r.presenter)
        << "</title><style>"
           "body{font-family:sans-serif;margin:1.2cm;color:#111}"
           "table{border-collapse:collapse}td,th{border:1px solid #aaa;padding:3px 6px;"
           "vertical-align:middle;font-size:90%}th{background:#eee}"
           ".ERROR{color:#a00;font-weight:bold}.WARNING{color:#a60}.note{color:#555}"
           "img.t{height:80px;display:block}img.m{height:80px;display:block}"
           "img.sheet{max-width:100%}tr{page-break-inside:avoid}</style></head><body>\n"
        << "<h1>" << html::escape(r.presenter) << "</h1>\n<p><b>Consent:</b> "
        << html::escape(r.consent) << "<br><b>Source:</b> " << html::escape(r.source)
        << "<br><b>Photos:</b> " << html::escape(r.sessionDir) << " (" << r.photos.size()
        << ")<br><b>Result:</b> " << html::escape(summary(r)) << "</p>\n";
    if (!r.general.empty()) {
        out << "<ul>\n";
        for (const auto& f : r.general) {
            out << "<li class=\"" << severityName(f.severity) << "\">" << severityName(f.severity)
                << ": " << html::escape(f.text) << "</li>\n";
        }
        out << "</ul>\n";
    }
    out << "<table><tr><th>photo</th><th>file, role</th><th>registered</th>"
           "<th>yaw roll</th><th>residual px</th><th>gain R G B</th><th>sharpness</th>"
           "<th>findings</th></tr>\n";
    for (size_t i = 0; i < r.photos.size(); ++i) {
        const PhotoReport& p = r.photos[i];
        const Row row = rowOf(p, i == 0);
        out << "<tr><td>";
        if (!p.thumbnail.pixels.empty()) {
            out << "<img class=\"t\" alt=\"\" src=\"data:image/jpeg;base64,"
                << html::base64(ui::encodeJpeg(p.thumbnail, 80)) << "\">";
        }
        out << "</td><td>" << html::escape(p.file) << "<br>" << html::escape(p.role) << "<br>"
            << row.size
            << (p.exifOrientation != 1 ? " (EXIF " + std::to_string(p.exifOrientation) + ")" : "")
            << "</td><td>";
        const synth::RgbaImage* registered = i == 0 ? nullptr
                                             : i - 1 < base.mouths.size()
                                                 ? &base.mouths[i - 1].image
                                             : !base.eyesClosed.pixels.empty() ? &base.eyesClosed
                                                                               : nullptr;
        if (registered != nullptr) {
            out << "<img class=\"m\" alt=\"\" src=\"data:image/jpeg;base64,"
                << html::base64(ui::encodeJpeg(*registered, 85)) << "\">";
        }
        out << "</td><td>" << row.pose << "</td><td>" << row.residual << "</td><td>" << row.gain
            << "</td><td>" << row.sharpness << "</td><td>";
        for (const auto& f : p.findings) {
            out << "<div class=\"" << severityName(f.severity) << "\">" << severityName(f.severity)
                << ": " << html::escape(f.text) << "</div>";
        }
        out << "</td></tr>\n";
    }
    out << "</table>\n";
    if (!base.mouths.empty()) {
        out << "<h2>Contact sheet (" << tables.visemes().size()
            << " visemes, anchors drawn)</h2>\n<img class=\"sheet\" alt=\"contact sheet\" "
               "src=\"contact-sheet.png\">\n";
    }
    out << "</body></html>\n";
    return out.str();
}

}  // namespace rosto::photo_builder
