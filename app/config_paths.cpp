#include "config_paths.hpp"

#include <cstdlib>
#include <system_error>

namespace rosto::app {

namespace {
bool hasTables(const std::filesystem::path& dir) {
    std::error_code ec;
    return std::filesystem::is_regular_file(dir / kTablesRelativePath, ec);
}
}  // namespace

std::optional<std::filesystem::path> findConfigDir() {
    if (const char* env = std::getenv("ROSTO_CONFIG_DIR"); env != nullptr && *env != '\0') {
        return std::filesystem::path(env);
    }
    std::error_code ec;
    const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (ec) {
        return std::nullopt;
    }
    // Relative to the executable, so a moved build tree or install keeps working:
    // build/bin/rosto → ../../config; PREFIX/bin/rosto → ../share/rosto/config.
    const auto bin = exe.parent_path();
    for (const auto& candidate :
         {bin / ".." / ".." / "config", bin / ".." / "share" / "rosto" / "config"}) {
        if (hasTables(candidate)) {
            return candidate.lexically_normal();
        }
    }
    return std::nullopt;
}

std::optional<std::filesystem::path> findBuiltInPresenter() {
    if (const char* env = std::getenv("ROSTO_PRESENTER_DIR"); env != nullptr && *env != '\0') {
        return std::filesystem::path(env);
    }
    std::error_code ec;
    const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (ec) {
        return std::nullopt;
    }
    const auto bin = exe.parent_path();
    for (const auto& candidate :
         {bin / ".." / "presenter", bin / ".." / "share" / "rosto" / "presenter"}) {
        if (std::filesystem::is_regular_file(candidate / "manifest.txt", ec)) {
            return candidate.lexically_normal();
        }
    }
    return std::nullopt;
}

}  // namespace rosto::app
