#include "data_paths.hpp"

#include <cstdlib>
#include <stdexcept>
#include <system_error>

namespace rosto::cli {

namespace {

// `environment` if set, else `relativeToBin` (relative to the executable's folder, so a moved
// build tree or install keeps working) when it holds `marker`.
std::optional<std::filesystem::path> findFolder(const char* environment,
                                                const std::filesystem::path& relativeToBin,
                                                const std::filesystem::path& marker) {
    if (const char* env = std::getenv(environment); env != nullptr && *env != '\0') {
        return std::filesystem::path(env);
    }
    std::error_code ec;
    const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (ec) {
        return std::nullopt;
    }
    const auto candidate = exe.parent_path() / relativeToBin;
    if (std::filesystem::is_regular_file(candidate / marker, ec)) {
        return candidate.lexically_normal();
    }
    return std::nullopt;
}

}  // namespace

std::optional<std::filesystem::path> findConfigDir() {
    return findFolder("ROSTO_CONFIG_DIR", "../share/rosto/config", kTablesRelativePath);
}

std::optional<std::filesystem::path> findBuiltInPresenter() {
    return findFolder("ROSTO_PRESENTER_DIR", "../share/rosto/presenter", "manifest.txt");
}

std::filesystem::path requireConfigDir() {
    const auto dir = findConfigDir();
    if (!dir) {
        throw std::runtime_error(
            "cannot find the data folder (share/rosto/config/phonetics/pt-br.visemes beside the "
            "program's bin/ folder); set ROSTO_CONFIG_DIR or pass --tables FILE");
    }
    return *dir;
}

std::filesystem::path requireBuiltInPresenter() {
    const auto dir = findBuiltInPresenter();
    if (!dir) {
        throw std::runtime_error(
            "the built-in presenter was not found (share/rosto/presenter beside the program's "
            "bin/ folder, made at build time); pass --base DIR or set ROSTO_PRESENTER_DIR");
    }
    return *dir;
}

}  // namespace rosto::cli
