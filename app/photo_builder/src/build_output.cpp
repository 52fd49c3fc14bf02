// Writing a built base: everything goes to a temporary folder beside the target, which is renamed
// into place at the end, so a failed build leaves nothing half-written, and a base that was
// there is replaced (with --force) only once the new one is complete.

#include <unistd.h>

#include <system_error>

#include "rosto/core/error.hpp"
#include "rosto/core/file_io.hpp"
#include "rosto/photo_builder/base_builder.hpp"
#include "rosto/presenter/contact_sheet.hpp"

namespace rosto::photo_builder {

namespace {

bool isImageBase(const std::filesystem::path& dir) {
    std::error_code ec;
    const auto manifest = dir / synth::kManifestName;
    if (!std::filesystem::is_regular_file(manifest, ec)) {
        return false;
    }
    try {
        return core::readFile(manifest, 1 << 20).rfind("rosto-image-base", 0) == 0;
    } catch (const core::InputError&) {
        return false;
    }
}

std::filesystem::path besides(const std::filesystem::path& out, const std::string& what) {
    const auto absolute = std::filesystem::absolute(out).lexically_normal();
    const auto parent =
        absolute.has_filename() ? absolute.parent_path() : absolute.parent_path().parent_path();
    const auto name =
        absolute.has_filename() ? absolute.filename() : absolute.parent_path().filename();
    return parent / ("." + name.string() + "." + what + "-" + std::to_string(::getpid()));
}

}  // namespace

void checkOutputFolder(const std::filesystem::path& out, bool force) {
    std::error_code ec;
    if (!std::filesystem::exists(out, ec)) {
        return;
    }
    if (!std::filesystem::is_directory(out, ec)) {
        throw core::InputError(out.string(), 0,
                               "exists and is not a folder; refusing to replace it");
    }
    if (std::filesystem::is_empty(out, ec)) {
        return;
    }
    if (!force) {
        throw core::InputError(out.string(), 0,
                               "already exists; refusing to overwrite it (--force replaces an "
                               "image base once the new one is complete)");
    }
    if (!isImageBase(out)) {
        throw core::InputError(out.string(), 0,
                               "is not an image base (no manifest.txt of one); refusing to "
                               "replace it, even with --force");
    }
}

void writeBuild(const BuildResult& result, const synth::PhoneticTables& tables,
                const std::filesystem::path& out, bool force) {
    if (result.report.failed() || result.base.mouths.empty()) {
        throw std::invalid_argument("writeBuild: the build failed; nothing to write");
    }
    checkOutputFolder(out, force);
    const auto temporary = besides(out, "building");
    std::filesystem::remove_all(temporary);  // a crashed build of ours, same name and pid
    try {
        synth::saveImageBase(result.base, tables, temporary);
        presenter::ContactSheetOptions sheet;
        sheet.anchors = true;
        sheet.note = "Consent: " + result.report.consent;
        presenter::writeContactSheet(result.base, tables, temporary / "contact-sheet.png", sheet);
        core::writeFileAtomically(temporary / "report.txt", reportText(result.report));
        core::writeFileAtomically(temporary / "report.html",
                                  reportHtml(result.report, result.base, tables));
        std::error_code ec;
        if (std::filesystem::exists(out, ec)) {
            const auto old = besides(out, "replaced");
            std::filesystem::rename(out, old);
            try {
                std::filesystem::rename(temporary, out);
            } catch (...) {
                std::filesystem::rename(old, out);
                throw;
            }
            std::filesystem::remove_all(old, ec);
        } else {
            std::filesystem::rename(temporary, out);
        }
    } catch (...) {
        std::error_code ec;
        std::filesystem::remove_all(temporary, ec);
        throw;
    }
}

}  // namespace rosto::photo_builder
