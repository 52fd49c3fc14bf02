#include "rosto/core/file_io.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include "rosto/core/error.hpp"

namespace rosto::core {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void failWrite(const fs::path& path, const std::string& what) {
    throw std::runtime_error("cannot write " + path.string() + ": " + what);
}

// fsync on a path: the data (or, for a folder, the new name) is on disk when it returns.
void syncPath(const fs::path& path, bool folder) {
    const int fd = ::open(path.c_str(), (folder ? O_RDONLY | O_DIRECTORY : O_WRONLY) | O_CLOEXEC);
    if (fd < 0) {
        if (folder) {
            return;  // some file systems refuse to open folders; the rename still happened
        }
        failWrite(path, std::strerror(errno));
    }
    const bool ok = ::fsync(fd) == 0 || (folder && (errno == EINVAL || errno == EROFS));
    const int saved = errno;
    ::close(fd);
    if (!ok) {
        failWrite(path, std::strerror(saved));
    }
}

}  // namespace

std::string readFile(const fs::path& path, std::size_t maxBytes) {
    const std::string name = path.string();
    std::error_code ec;
    const auto status = fs::status(path, ec);
    if (ec || !fs::exists(status)) {
        throw InputError(name, 0, "cannot open file (does it exist and is it readable?)");
    }
    if (fs::is_directory(status)) {
        throw InputError(name, 0, "is a folder, expected a file");
    }
    if (!fs::is_regular_file(status)) {
        throw InputError(name, 0,
                         "is not a regular file (a device, FIFO or socket), expected a file");
    }
    const auto size = fs::file_size(path, ec);
    if (!ec && size > maxBytes) {
        throw InputError(name, 0,
                         "is " + std::to_string(size) + " bytes, more than the " +
                             std::to_string(maxBytes) + " this reader accepts");
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        throw InputError(name, 0, "cannot open file (does it exist and is it readable?)");
    }
    std::string bytes;
    char buffer[1 << 16];
    while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
        bytes.append(buffer, static_cast<size_t>(in.gcount()));
        if (bytes.size() > maxBytes) {  // the file grew while being read
            throw InputError(
                name, 0,
                "is more than the " + std::to_string(maxBytes) + " bytes this reader accepts");
        }
    }
    if (in.bad()) {
        throw InputError(name, 0, "read error");
    }
    return bytes;
}

AtomicFile::AtomicFile(fs::path target) : target_(std::move(target)) {
    temporary_ = target_;
    temporary_ += ".partial";
    temporary_ += target_.extension();
}

AtomicFile::~AtomicFile() {
    if (!committed_) {
        std::error_code ec;
        fs::remove(temporary_, ec);
    }
}

void AtomicFile::commit() {
    syncPath(temporary_, false);
    std::error_code ec;
    fs::rename(temporary_, target_, ec);
    if (ec) {
        failWrite(target_, ec.message());
    }
    committed_ = true;
    const fs::path folder = target_.has_parent_path() ? target_.parent_path() : fs::path(".");
    syncPath(folder, true);
}

void writeFileAtomically(const fs::path& path, std::string_view bytes) {
    AtomicFile file(path);
    {
        std::ofstream out(file.temporary(), std::ios::binary | std::ios::trunc);
        out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        out.close();
        if (!out) {
            failWrite(path, "the disk may be full or the folder not writable");
        }
    }
    file.commit();
}

}  // namespace rosto::core
