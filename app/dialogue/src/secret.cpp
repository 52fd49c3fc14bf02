#include "rosto/dialogue/secret.hpp"

#include <sys/mman.h>

#include <bitset>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <new>

namespace rosto::dialogue {

namespace {

// Writes that the compiler may not drop as dead stores.
void wipeBytes(void* p, size_t n) noexcept {
    auto* volatile bytes = static_cast<volatile unsigned char*>(p);
    for (size_t i = 0; i < n; ++i) {
        bytes[i] = 0;
    }
}

// 64 KiB in blocks of 64 bytes: a whole session's slots (a few dozen short values) many times
// over, within the 8 MiB that systemd allows a service to lock by default.
class Pool {
  public:
    static constexpr size_t kBlock = 64;
    static constexpr size_t kBlocks = 1024;

    Pool() {
        void* m = ::mmap(nullptr, kBlock * kBlocks, PROT_READ | PROT_WRITE,
                         MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
        if (m == MAP_FAILED) {
            return;
        }
        base_ = static_cast<unsigned char*>(m);
        ::madvise(base_, kBlock * kBlocks, MADV_DONTDUMP);
        locked_ = ::mlock(base_, kBlock * kBlocks) == 0;
    }

    void* allocate(size_t bytes) {
        const size_t need = (bytes + kBlock - 1) / kBlock;
        const std::lock_guard<std::mutex> lock(mutex_);
        if (base_ == nullptr || need == 0 || need > kBlocks) {
            return nullptr;
        }
        for (size_t start = 0; start + need <= kBlocks;) {
            size_t run = 0;
            while (run < need && !used_[start + run]) {
                ++run;
            }
            if (run == need) {
                for (size_t i = 0; i < need; ++i) {
                    used_[start + i] = true;
                }
                inUse_ += need * kBlock;
                return base_ + start * kBlock;
            }
            start += run + 1;
        }
        return nullptr;
    }

    bool owns(const void* p) const {
        const auto* b = static_cast<const unsigned char*>(p);
        return base_ != nullptr && b >= base_ && b < base_ + kBlock * kBlocks;
    }

    void release(void* p, size_t bytes) {
        const size_t need = (bytes + kBlock - 1) / kBlock;
        wipeBytes(p, need * kBlock);
        const std::lock_guard<std::mutex> lock(mutex_);
        const size_t first = static_cast<size_t>(static_cast<unsigned char*>(p) - base_) / kBlock;
        for (size_t i = 0; i < need && first + i < kBlocks; ++i) {
            used_[first + i] = false;
        }
        inUse_ -= need * kBlock;
    }

    size_t inUse() {
        const std::lock_guard<std::mutex> lock(mutex_);
        return inUse_;
    }
    bool locked() const { return locked_; }

  private:
    unsigned char* base_ = nullptr;
    bool locked_ = false;
    std::mutex mutex_;
    std::bitset<kBlocks> used_;
    size_t inUse_ = 0;
};

Pool& pool() {
    static Pool* p = new Pool;  // never destroyed: secrets may be freed during static teardown
    return *p;
}

}  // namespace

namespace secret_memory {

void* allocate(size_t bytes) {
    if (void* p = pool().allocate(bytes)) {
        return p;
    }
    if (void* p = std::malloc(bytes == 0 ? 1 : bytes)) {
        return p;
    }
    throw std::bad_alloc();
}

void release(void* p, size_t bytes) noexcept {
    if (p == nullptr) {
        return;
    }
    if (pool().owns(p)) {
        pool().release(p, bytes);
        return;
    }
    wipeBytes(p, bytes);
    std::free(p);
}

size_t inUse() {
    return pool().inUse();
}

bool locked() {
    return pool().locked();
}

}  // namespace secret_memory

void wipe(SecretString& s) noexcept {
    wipeBytes(s.data(), s.capacity());
    s.clear();
}

void wipe(std::string& s) noexcept {
    wipeBytes(s.data(), s.capacity());
    s.clear();
}

}  // namespace rosto::dialogue
