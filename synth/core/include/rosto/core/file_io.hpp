#pragma once

// Reading and writing whole files, the one way the product does it: reads name the file in their
// errors; writes go to a temporary file beside the target that is flushed to disk and renamed
// over it, so a crash or a full disk never leaves half a file where a good one was.

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace rosto::core {

// The largest file readFile accepts unless told otherwise: far above any script, table,
// transcription or recording the product reads, far below what would exhaust a terminal.
inline constexpr std::size_t kMaxInputFileBytes = std::size_t{256} << 20;

// The bytes of a regular file. InputError naming the file when it is missing, a folder, not a
// regular file (a device or FIFO could be endless), unreadable, or larger than `maxBytes`.
std::string readFile(const std::filesystem::path& path, std::size_t maxBytes = kMaxInputFileBytes);

// Replaces `path` with `bytes` atomically (temporary file, fsync, rename, fsync of the folder).
// Throws std::runtime_error naming the file on failure; the old file is then untouched.
void writeFileAtomically(const std::filesystem::path& path, std::string_view bytes);

// For writers that insist on a file name of their own (libpng, FFmpeg's muxer): they write to
// temporary(), then commit() puts it in place atomically. Without commit() the temporary file is
// removed, so a failed write leaves nothing behind.
class AtomicFile {
  public:
    explicit AtomicFile(std::filesystem::path target);
    ~AtomicFile();
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    // TARGET.partial.EXT: beside the target (same file system, so the rename is atomic), with
    // the target's extension for writers that choose a format by it.
    const std::filesystem::path& temporary() const { return temporary_; }
    // Flushes the temporary file to disk and renames it over the target.
    void commit();

  private:
    std::filesystem::path target_;
    std::filesystem::path temporary_;
    bool committed_ = false;
};

}  // namespace rosto::core
