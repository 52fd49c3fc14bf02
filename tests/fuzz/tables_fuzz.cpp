// The phonetic tables (an operator may ship their own with --tables).
#include "fuzz.hpp"
#include "rosto/synth/phonetic_tables.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    return rosto::fuzz::expectInputErrorOnly(
        [&] { rosto::synth::PhoneticTables::parse(rosto::fuzz::bytesOf(data, size), "fuzz"); });
}
