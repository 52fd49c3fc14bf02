#include "config_paths.hpp"

#include <cstdlib>
#include <system_error>

namespace rosto::app {

namespace {

// `environment` if set, else the first of `relativeToBin` (relative to the executable's folder,
// so a moved build tree or install keeps working) that holds `marker`.
std::optional<std::filesystem::path> findFolder(
    const char* environment, std::initializer_list<std::filesystem::path> relativeToBin,
    const std::filesystem::path& marker) {
    if (const char* env = std::getenv(environment); env != nullptr && *env != '\0') {
        return std::filesystem::path(env);
    }
    std::error_code ec;
    const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (ec) {
        return std::nullopt;
    }
    for (const auto& relative : relativeToBin) {
        const auto candidate = exe.parent_path() / relative;
        if (std::filesystem::is_regular_file(candidate / marker, ec)) {
            return candidate.lexically_normal();
        }
    }
    return std::nullopt;
}

}  // namespace

std::optional<std::filesystem::path> findConfigDir() {
    // build/bin/rosto → ../../config; PREFIX/bin/rosto → ../share/rosto/config
    return findFolder("ROSTO_CONFIG_DIR", {"../../config", "../share/rosto/config"},
                      kTablesRelativePath);
}

std::optional<std::filesystem::path> findBuiltInPresenter() {
    // build/bin/rosto → ../presenter (made at build time); PREFIX/bin/rosto →
    // ../share/rosto/presenter
    return findFolder("ROSTO_PRESENTER_DIR", {"../presenter", "../share/rosto/presenter"},
                      "manifest.txt");
}

}  // namespace rosto::app
