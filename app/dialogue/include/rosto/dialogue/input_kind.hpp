#pragma once

// Each kind of typed answer in one row, the one place its facts live: what a script calls it,
// its places, the entry's mask, the keys that type it, how it is read back, which formats can
// write it, how the text runner describes it, and what the demo customer types. A new kind is a
// new row here (and its parsing in input.cpp), not a case in seven files.

#include <optional>
#include <string>
#include <string_view>

#include "rosto/dialogue/format.hpp"
#include "rosto/dialogue/script.hpp"

namespace rosto::dialogue {

struct Wording;
struct InputRequest;

struct InputKindRow {
    // How the read-back says the value: "123.456.789-09" by the mask, "18/12/2026" as a date,
    // "1 2 3" one by one, "dia 15", as it is ("sim"), or as money ("R$ 30,00": "trinta reais").
    enum class ReadBack { ByMask, AsDate, OneByOne, AsDay, AsIs, AsMoney };

    InputKind kind;
    const char* name;    // as a script writes it: kind: cpf
    int places;          // fixed places (a CPF's 11); 0: the ask's length, or none
    bool lengthFromAsk;  // digits and code: the ask's `length` is the places
    const char* mask;    // the entry's places and punctuation ("___.___.___-__"); "" none
    bool letters;        // A-Z are typed as well as digits (a booking code)
    int shortestAnswer;  // characters, when neither the length nor a minimum says more
    ReadBack readBack;
    unsigned formats;  // the placeholder formats that can write it: a bit per Format
    std::string Wording::*expectation;  // the line under the entry; nullptr: digits' own rule
    const char* described;              // rosto dialogue's words ({n}: the places)
    const char* demoAnswer;             // what the demo customer types (cut to the places)
};

const InputKindRow& rowOf(InputKind kind);
// The kind a script's name stands for, nullopt for an unknown name.
std::optional<InputKind> inputKindNamed(std::string_view name);
const char* nameOf(InputKind kind);

// Whether `format` can write a value of `kind` ({conta:digits} can, {conta:money} cannot).
bool formatFits(Format format, InputKind kind);
// The places an entry has (11 for a CPF, the ask's length for digits and codes), 0 when the
// places are not fixed.
int placesOf(const InputRequest& input);
// The entry as the screen draws it before anything is typed: places and punctuation.
std::string maskOf(const InputRequest& input);
// `value` in the places of `mask` ("___.___.___-__" and "52998224725": "529.982.247-25"), as
// far as the value goes.
std::string inMask(std::string_view mask, std::string_view value);
// The fewest characters an answer to `ask` can have.
size_t shortestAnswerOf(const Ask& ask);
// What the demo customer (and the tests' customers) type: a valid answer to `ask`.
std::string demoAnswerOf(const Ask& ask);
// That answer as its slot keeps it (and a host is sent it): "2026-12-18", "30.00".
std::string demoValueOf(const Ask& ask);

}  // namespace rosto::dialogue
