// The holder of what customers type: its memory is wiped when it is given back.

#include "rosto/dialogue/secret.hpp"

#include <gtest/gtest.h>

#include <cstring>

namespace rosto::dialogue {
namespace {

// The pool's memory stays mapped for the whole run, so a test may look at a block after it was
// given back (the heap's could not be read then).
TEST(SecretMemory, AValueIsWipedWhenItIsFreed) {
    const size_t before = secret_memory::inUse();
    const char* where = nullptr;
    {
        SecretSlots slots;
        slots["conta"] = toSecret("907531 and a value long enough to leave the string");
        where = slots["conta"].data();
        EXPECT_GT(secret_memory::inUse(), before);
        EXPECT_EQ(std::memcmp(where, "907531", 6), 0);
    }
    EXPECT_EQ(secret_memory::inUse(), before);
    for (size_t i = 0; i < 40; ++i) {
        EXPECT_EQ(where[i], 0) << i;
    }
}

TEST(SecretMemory, ShortValuesInsideTheMapsNodesAreWipedToo) {
    const size_t before = secret_memory::inUse();
    {
        SecretSlots slots;
        slots["dia"] = toSecret("15");
        EXPECT_GT(secret_memory::inUse(), before) << "the node itself is secret memory";
    }
    EXPECT_EQ(secret_memory::inUse(), before);
}

TEST(SecretMemory, WipeEmptiesInPlace) {
    SecretString typed = toSecret("123456");
    const char* where = typed.data();
    wipe(typed);
    EXPECT_TRUE(typed.empty());
    EXPECT_EQ(std::memcmp(where, "\0\0\0\0\0\0", 6), 0);
}

TEST(SecretMemory, AHolderKeepsAShortValueInThePoolNotInsideItself) {
    const size_t before = secret_memory::inUse();
    SecretString typed = secretHolder();
    typed += "1234";  // a PIN: short enough for the string's own 15-character buffer
    const auto inside = [&] {
        const auto* object = reinterpret_cast<const char*>(&typed);
        return typed.data() >= object && typed.data() < object + sizeof typed;
    };
    EXPECT_FALSE(inside()) << "the characters are in the string object itself";
    EXPECT_GT(secret_memory::inUse(), before) << "from the locked pool";
    wipe(typed);
    typed += "5678";
    EXPECT_FALSE(inside()) << "wipe keeps the pool's block";
    typed.pop_back();
    EXPECT_FALSE(inside());
}

}  // namespace
}  // namespace rosto::dialogue
