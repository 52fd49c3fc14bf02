#include "presenter_cache.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>

#include "data_paths.hpp"
#include "rosto/cli/version.hpp"
#include "rosto/core/file_io.hpp"
#include "rosto/presenter/drawing.hpp"

namespace rosto::cli {

namespace {

// What the drawing depends on: its code (digested by the build), the postures and the phonetic
// tables.
std::string keyOf(const std::filesystem::path& configDir, double scale) {
    std::string content;
    for (const char* file : {kPosturesRelativePath, kTablesRelativePath}) {
        content += core::readFile(configDir / file);
    }
    char key[128];
    std::snprintf(key, sizeof key, "presenter-%s-%s-%016zx-%.4f", kVersion,
                  presenter::kDrawingDigest, std::hash<std::string>{}(content), scale);
    return key;
}

}  // namespace

std::optional<std::filesystem::path> presenterCacheDir() {
    if (const char* systemd = std::getenv("CACHE_DIRECTORY"); systemd && *systemd) {
        const std::string first(systemd, std::string_view(systemd).find(':'));
        return std::filesystem::path(first);
    }
    if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg == '/') {
        return std::filesystem::path(xdg) / "rosto";
    }
    if (const char* home = std::getenv("HOME"); home && *home == '/') {
        return std::filesystem::path(home) / ".cache" / "rosto";
    }
    return std::nullopt;
}

synth::ImageBase cachedPresenter(const std::optional<std::filesystem::path>& cacheDir,
                                 const std::filesystem::path& configDir, double scale,
                                 const synth::PhoneticTables& tables,
                                 const std::function<synth::ImageBase(double)>& draw,
                                 const core::WarningSink& warn) {
    if (!cacheDir) {
        return draw(scale);
    }
    const std::filesystem::path kept = *cacheDir / keyOf(configDir, scale);
    std::error_code ec;
    if (std::filesystem::is_directory(kept, ec)) {
        try {
            return synth::loadImageBase(kept, tables);
        } catch (const std::exception& e) {
            warn("presenter cache: " + kept.string() + " cannot be read (" + e.what() +
                 "); drawing it again");
            std::filesystem::remove_all(kept, ec);
        }
    }
    synth::ImageBase drawn = draw(scale);
    // written beside, then renamed: a kiosk stopped half-way leaves no half-written presenter
    const std::filesystem::path partial =
        kept.string() + ".partial-" + std::to_string(static_cast<long>(::getpid()));
    try {
        std::filesystem::create_directories(*cacheDir);
        std::filesystem::remove_all(partial, ec);
        synth::saveImageBase(drawn, tables, partial);
        std::filesystem::rename(partial, kept);
        // what an earlier version or other presenter files drew is never read again
        const std::string current = kept.filename().string();
        const std::string family = current.substr(0, current.rfind('-') + 1);
        for (const auto& e : std::filesystem::directory_iterator(*cacheDir, ec)) {
            const std::string name = e.path().filename().string();
            if (name.rfind("presenter-", 0) == 0 && name.rfind(family, 0) != 0) {
                std::filesystem::remove_all(e.path(), ec);
            }
        }
    } catch (const std::exception& e) {
        std::filesystem::remove_all(partial, ec);
        warn("presenter cache: cannot keep the drawn presenter in " + cacheDir->string() + " (" +
             e.what() + "); it is drawn at every start");
    }
    return drawn;
}

}  // namespace rosto::cli
