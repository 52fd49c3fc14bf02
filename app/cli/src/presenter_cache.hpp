#pragma once

// The built-in presenter drawn at the size a screen shows it, kept on disk: drawing it with
// Cairo at 1.5× takes seconds on a kiosk's CPU, and a kiosk restarted by its watchdog must show
// the attendant at once. Keyed by the program's version, the presenter's own files and the
// scale; a kept copy that cannot be read is drawn again.

#include <filesystem>
#include <functional>
#include <optional>

#include "rosto/core/log.hpp"
#include "rosto/synth/image_base.hpp"
#include "rosto/synth/phonetic_tables.hpp"

namespace rosto::cli {

// Where drawn presenters are kept: systemd's CACHE_DIRECTORY (the service's /var/cache/rosto),
// else $XDG_CACHE_HOME/rosto or ~/.cache/rosto; nullopt when none can be used.
std::optional<std::filesystem::path> presenterCacheDir();

// `draw(scale)`'s presenter from `cacheDir` when it has it, else drawn and kept there (written
// whole or not at all). Without a cache folder, drawn.
synth::ImageBase cachedPresenter(const std::optional<std::filesystem::path>& cacheDir,
                                 const std::filesystem::path& configDir, double scale,
                                 const synth::PhoneticTables& tables,
                                 const std::function<synth::ImageBase(double)>& draw,
                                 const core::WarningSink& warn);

}  // namespace rosto::cli
