#pragma once

// A JSON document checked against one of the host API's schemas (config/host/) by a validator
// that is not this project's: python3-jsonschema. "" when it conforms, else what it says.

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "support/temp_dir.hpp"

namespace rosto::test {

inline std::string schemaProblems(const std::string& schemaName, const std::string& document) {
    TempDir dir;
    const std::filesystem::path doc = dir.path() / "doc.json";
    std::ofstream(doc) << document;
    const std::string schema =
        std::string(ROSTO_SOURCE_CONFIG_DIR) + "/host/" + schemaName + ".schema.json";
    // the sanitizers' preload is the test's, not python's
    const std::string command =
        "env -u LD_PRELOAD python3 -c 'import json, sys, jsonschema\n"
        "schema = json.load(open(sys.argv[1]))\n"
        "v = jsonschema.Draft202012Validator(schema)\n"
        "errors = [e.message for e in v.iter_errors(json.load(open(sys.argv[2])))]\n"
        "print(\"; \".join(errors) if errors else \"OK\")' '" +
        schema + "' '" + doc.string() + "' 2>&1";
    std::string out;
    if (FILE* p = ::popen(command.c_str(), "r")) {
        std::array<char, 512> buffer{};
        while (std::fgets(buffer.data(), buffer.size(), p) != nullptr) {
            out += buffer.data();
        }
        ::pclose(p);
    }
    while (!out.empty() && out.back() == '\n') {
        out.pop_back();
    }
    return out == "OK" ? std::string() : out.empty() ? "python3-jsonschema gave no answer" : out;
}

}  // namespace rosto::test
