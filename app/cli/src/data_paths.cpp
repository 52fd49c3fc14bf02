#include "data_paths.hpp"

#include <cstdlib>
#include <stdexcept>
#include <system_error>

namespace rosto::cli {

namespace {

// The folder of the running program (PREFIX/bin); none where /proc cannot say.
std::optional<std::filesystem::path> programFolder() {
    std::error_code ec;
    const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (ec) {
        return std::nullopt;
    }
    return exe.parent_path();
}

const char* environmentValue(const char* name) {
    const char* value = std::getenv(name);
    return value != nullptr && *value != '\0' ? value : nullptr;
}

// `environment` if set, else `relativeToBin` (relative to the executable's folder, so a moved
// build tree or install keeps working), when it holds `marker`.
std::optional<std::filesystem::path> findFolder(const char* environment,
                                                const std::filesystem::path& relativeToBin,
                                                const std::filesystem::path& marker) {
    std::error_code ec;
    if (const char* env = environmentValue(environment)) {
        if (std::filesystem::is_regular_file(std::filesystem::path(env) / marker, ec)) {
            return std::filesystem::path(env);
        }
        return std::nullopt;
    }
    const auto bin = programFolder();
    if (!bin) {
        return std::nullopt;
    }
    const auto candidate = *bin / relativeToBin;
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

namespace {

// Names the variable when it is what points at the wrong place.
void requireEnvironmentFolderHolds(const char* environment, const char* marker) {
    if (const char* env = environmentValue(environment)) {
        throw std::runtime_error(std::string(environment) + " is '" + env + "', which has no " +
                                 marker + ": point it at a folder that does, or unset it");
    }
}

}  // namespace

std::filesystem::path requireConfigDir() {
    const auto dir = findConfigDir();
    if (!dir) {
        requireEnvironmentFolderHolds("ROSTO_CONFIG_DIR", kTablesRelativePath);
        throw std::runtime_error(
            "cannot find the data folder (share/rosto/config/phonetics/pt-br.visemes beside the "
            "program's bin/ folder); set ROSTO_CONFIG_DIR or pass --tables FILE");
    }
    return *dir;
}

std::filesystem::path requireBuiltInPresenter() {
    const auto dir = findBuiltInPresenter();
    if (!dir) {
        requireEnvironmentFolderHolds("ROSTO_PRESENTER_DIR", "manifest.txt");
        throw std::runtime_error(
            "the built-in presenter was not found (share/rosto/presenter beside the program's "
            "bin/ folder, made at build time); pass --base DIR or set ROSTO_PRESENTER_DIR");
    }
    return *dir;
}

std::filesystem::path operatorFile(const std::filesystem::path& file) {
    std::error_code ec;
    if (const auto bin = programFolder(); bin && !environmentValue("ROSTO_CONFIG_DIR")) {
        // PREFIX/bin/rosto: /usr's files are in /etc (and ROOT/usr's, a package unpacked into
        // ROOT, in ROOT/etc), any other prefix's in PREFIX/etc
        const auto prefix = bin->parent_path();
        const auto etc = prefix.filename() == "usr" ? prefix.parent_path() / "etc" / "rosto"
                                                    : prefix / "etc" / "rosto";
        if (std::filesystem::is_regular_file(etc / file, ec)) {
            return etc / file;
        }
    }
    return requireConfigDir() / file;
}

}  // namespace rosto::cli
