#include "curl_memory.hpp"

#include <curl/curl.h>
#include <malloc.h>

#include <cstdlib>
#include <cstring>
#include <mutex>

namespace rosto::host::curl_memory {

namespace {

std::mutex watchMutex;
std::function<void(std::string_view, bool)>& watcher() {
    static auto* w = new std::function<void(std::string_view, bool)>;  // outlives libcurl
    return *w;
}

void wipeAndFree(void* p) {
    if (p == nullptr) {
        return;
    }
    const size_t size = ::malloc_usable_size(p);
    {
        const std::lock_guard<std::mutex> lock(watchMutex);
        if (watcher()) {
            watcher()(std::string_view(static_cast<const char*>(p), size), false);
        }
    }
    ::explicit_bzero(p, size);
    {
        const std::lock_guard<std::mutex> lock(watchMutex);
        if (watcher()) {
            watcher()(std::string_view(static_cast<const char*>(p), size), true);
        }
    }
    std::free(p);
}

// A block that grows moves to a new one, and the old one is wiped: realloc would free it as
// it is.
void* wipingRealloc(void* p, size_t size) {
    if (p == nullptr) {
        return std::malloc(size);
    }
    const size_t old = ::malloc_usable_size(p);
    if (size <= old && size != 0) {
        return p;
    }
    void* grown = size == 0 ? nullptr : std::malloc(size);
    if (grown == nullptr && size != 0) {
        return nullptr;  // the old block stays as it was, as realloc leaves it
    }
    if (grown != nullptr) {
        std::memcpy(grown, p, old);
    }
    wipeAndFree(p);
    return grown;
}

char* copyOf(const char* s) {
    const size_t n = std::strlen(s) + 1;
    auto* out = static_cast<char*>(std::malloc(n));
    if (out != nullptr) {
        std::memcpy(out, s, n);
    }
    return out;
}

}  // namespace

void start() {
    static std::once_flag started;
    std::call_once(started, [] {
        curl_global_init_mem(CURL_GLOBAL_DEFAULT, std::malloc, wipeAndFree, wipingRealloc, copyOf,
                             std::calloc);
    });
}

void watchFreedBlocks(std::function<void(std::string_view, bool)> watch) {
    const std::lock_guard<std::mutex> lock(watchMutex);
    watcher() = std::move(watch);
}

}  // namespace rosto::host::curl_memory
