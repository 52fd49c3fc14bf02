#pragma once

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "rosto/dialogue/script.hpp"
#include "support/temp_dir.hpp"

namespace rosto::test {

// A script from text, written into its own folder with an optional data file beside it.
struct ScriptFixture {
    TempDir dir;
    dialogue::LoadResult result;

    explicit ScriptFixture(const std::string& yaml, const std::string& data = "") {
        if (!data.empty()) {
            std::ofstream(dir.path() / "dados.yaml") << data;
        }
        std::ofstream(dir.path() / "roteiro.yaml") << yaml;
        result = dialogue::loadScript(dir.path() / "roteiro.yaml");
    }

    const dialogue::Script& script() const {
        if (!result.ok()) {
            for (const auto& d : result.diagnostics) {
                ADD_FAILURE() << d.format();
            }
            static const dialogue::Script empty;
            return empty;
        }
        return *result.script;
    }

    // Every diagnostic, one per line, with the folder left out of the file names.
    std::string messages() const {
        std::string all;
        for (const auto& d : result.diagnostics) {
            std::string line = d.format();
            const std::string folder = dir.path().string() + "/";
            if (line.rfind(folder, 0) == 0) {
                line = line.substr(folder.size());
            }
            all += line + "\n";
        }
        return all;
    }
};

}  // namespace rosto::test
