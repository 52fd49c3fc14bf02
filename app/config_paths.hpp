#pragma once

#include <filesystem>
#include <optional>

namespace rosto::app {

// Finds the product's data folder (the repository's config/ in a build tree, or
// PREFIX/share/rosto/config when installed). ROSTO_CONFIG_DIR overrides the search.
std::optional<std::filesystem::path> findConfigDir();

// The built-in presenter's image base: build/presenter in a build tree (made at build time),
// PREFIX/share/rosto/presenter when installed. ROSTO_PRESENTER_DIR overrides the search.
std::optional<std::filesystem::path> findBuiltInPresenter();

// The phonetic tables file inside the data folder.
inline constexpr const char* kTablesRelativePath = "phonetics/pt-br.visemes";
// Voice and other settings.
inline constexpr const char* kSettingsRelativePath = "settings.conf";

}  // namespace rosto::app
