#pragma once

#include <filesystem>
#include <optional>

namespace rosto::cli {

// Where the program finds its data. The build tree has the installed layout (bin/rosto beside
// share/rosto/), so one rule serves both: PREFIX/bin/rosto reads PREFIX/share/rosto/config (the
// repository's config/ in a build tree) and PREFIX/share/rosto/presenter (drawn at build time).
// ROSTO_CONFIG_DIR and ROSTO_PRESENTER_DIR override the search.
std::optional<std::filesystem::path> findConfigDir();
std::optional<std::filesystem::path> findBuiltInPresenter();

// The same, or a clear error (exit status 1) saying what is missing and how to point at it.
std::filesystem::path requireConfigDir();
std::filesystem::path requireBuiltInPresenter();

// The operator's folder (settings.conf, kiosk.conf): ROSTO_CONFIG_DIR when set; else the
// installation's: /etc/rosto for a program in /usr/bin (ROOT/etc/rosto in ROOT/usr/bin),
// PREFIX/etc/rosto for one in PREFIX/bin; else (a build tree) the data folder. `file` there, or the
// data folder's own `file` when the operator has none.
std::filesystem::path operatorFile(const std::filesystem::path& file);

// Files inside the data folder.
inline constexpr const char* kTablesRelativePath = "phonetics/pt-br.visemes";
inline constexpr const char* kSettingsRelativePath = "settings.conf";
inline constexpr const char* kKioskConfigRelativePath = "kiosk.conf";
inline constexpr const char* kWordingRelativePath = "wording.conf";
inline constexpr const char* kPosturesRelativePath = "presenter/postures.txt";
inline constexpr const char* kNormalizerRelativePath = "speech/pt-br.normalizer";

}  // namespace rosto::cli
