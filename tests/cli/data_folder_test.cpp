// Where rosto finds its data: ROSTO_CONFIG_DIR chooses the data folder; pointing it at the
// wrong place is an environment failure (exit 1) that names the variable.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "rosto/cli/cli.hpp"
#include "support/scoped_env.hpp"
#include "support/temp_dir.hpp"

namespace rosto::cli {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

struct Result {
    int status;
    std::string out;
    std::string err;
};

// rosto ARGS with ROSTO_CONFIG_DIR as given (not the tests' usual source config/).
Result runWithConfigDir(const fs::path& dir, const std::vector<std::string>& args) {
    const test::ScopedEnv config("ROSTO_CONFIG_DIR", dir.c_str());
    std::istringstream in;
    std::ostringstream out;
    std::ostringstream err;
    const int status = runCli(args, in, out, err);
    return {status, out.str(), err.str()};
}

// The milliseconds of audio `rosto say TEXT --wav` reports.
double spokenMs(const Result& r) {
    std::smatch m;
    EXPECT_TRUE(std::regex_search(r.out, m, std::regex(": ([0-9.]+) ms, "))) << r.out << r.err;
    return m.empty() ? 0 : std::stod(m[1]);
}

TEST(DataFolder, RostoConfigDirIsTheFolderTheSettingsComeFrom) {
    test::TempDir temp;
    const fs::path fast = temp.path() / "fast";
    fs::copy(ROSTO_SOURCE_CONFIG_DIR, fast, fs::copy_options::recursive);
    std::ofstream(fast / "settings.conf", std::ios::app) << "rate 400\n";
    const std::vector<std::string> say = {"say", "Bom dia, em que posso ajudar?", "--wav",
                                          (temp.path() / "x.wav").string(), "--force"};
    const double normal = spokenMs(runWithConfigDir(ROSTO_SOURCE_CONFIG_DIR, say));
    const double quick = spokenMs(runWithConfigDir(fast, say));
    EXPECT_LT(quick, normal * 0.6) << "the copy's rate 400 was not used";

    // its files' errors name the copy
    std::ofstream(fast / "settings.conf", std::ios::app) << "rate fast\n";
    const Result bad = runWithConfigDir(fast, say);
    EXPECT_EQ(bad.status, kExitBadInput);
    EXPECT_THAT(bad.err, HasSubstr((fast / "settings.conf").string() + ":"));
}

TEST(DataFolder, PointingItAtAFolderWithoutTheDataIsAnEnvironmentFailure) {
    test::TempDir temp;
    const Result r = runWithConfigDir(temp.path() / "nada", {"normalize", "R$ 2,50"});
    EXPECT_EQ(r.status, kExitFailure);
    EXPECT_THAT(r.err, HasSubstr("ROSTO_CONFIG_DIR is '" + (temp.path() / "nada").string() +
                                 "', which has no phonetics/pt-br.visemes"));
    EXPECT_EQ(r.out, "");
}

}  // namespace
}  // namespace rosto::cli
