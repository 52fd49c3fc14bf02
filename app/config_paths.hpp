#pragma once

#include <filesystem>
#include <optional>

namespace rosto::app {

// Finds the product's data folder (the repository's config/ in a build tree, or
// PREFIX/share/rosto/config when installed). ROSTO_CONFIG_DIR overrides the search.
std::optional<std::filesystem::path> findConfigDir();

// The phonetic tables file inside the data folder.
inline constexpr const char* kTablesRelativePath = "phonetics/pt-br.visemes";
// Voice and other settings.
inline constexpr const char* kSettingsRelativePath = "settings.conf";
// The greeting `rosto demo` shows.
inline constexpr const char* kDemoSampleRelativePath = "samples/ola-bom-dia.phones";

}  // namespace rosto::app
