#pragma once

// What a customer typed (slot values, the entry being typed) lives in one holder: memory of its
// own, locked against swap and left out of core dumps where the system allows it, and wiped
// before it is freed, so that nothing of the last customer survives in the process's free memory
// or on disk. SecretString and SecretSlots are standard containers on that memory.

#include <cstddef>
#include <functional>
#include <map>
#include <string>

namespace rosto::dialogue {

namespace secret_memory {
// At least `bytes`, from the locked pool (or, when it is full, the heap); never null.
void* allocate(size_t bytes);
// Wipes `bytes` at `p` and gives them back.
void release(void* p, size_t bytes) noexcept;
// Bytes of the locked pool in use now, and whether the pool is locked against swap (mlock may
// be refused by the system's limit: the memory is still wiped and kept out of core dumps).
size_t inUse();
bool locked();
}  // namespace secret_memory

template <typename T>
struct SecretAllocator {
    using value_type = T;
    SecretAllocator() = default;
    template <typename U>
    SecretAllocator(const SecretAllocator<U>&) noexcept {}
    T* allocate(size_t n) { return static_cast<T*>(secret_memory::allocate(n * sizeof(T))); }
    void deallocate(T* p, size_t n) noexcept { secret_memory::release(p, n * sizeof(T)); }
    template <typename U>
    bool operator==(const SecretAllocator<U>&) const noexcept {
        return true;
    }
};

using SecretString = std::basic_string<char, std::char_traits<char>, SecretAllocator<char>>;
// Slot name -> value; the map's nodes (which hold short values in place) are secret memory too.
using SecretSlots = std::map<std::string, SecretString, std::less<>,
                             SecretAllocator<std::pair<const std::string, SecretString>>>;

inline SecretString toSecret(const std::string& s) {
    return SecretString(s.data(), s.size());
}
inline std::string fromSecret(const SecretString& s) {
    return std::string(s.data(), s.size());
}
// Characters a holder of one typed value reserves at once, so that the value lives in the
// locked pool and never in the string's own short buffer (15 characters inside the object,
// wherever the object is); `wipe` keeps the capacity.
inline constexpr size_t kSecretCapacity = 63;
inline SecretString secretHolder() {
    SecretString s;
    s.reserve(kSecretCapacity);
    return s;
}

// Wipes what `s` holds in place (including the characters kept inside the object) and empties
// it.
void wipe(SecretString& s) noexcept;
void wipe(std::string& s) noexcept;

}  // namespace rosto::dialogue
