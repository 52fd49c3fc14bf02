#include "rosto/kiosk/kiosk_config.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "rosto/core/error.hpp"

namespace rosto::kiosk {
namespace {

using ::testing::HasSubstr;

std::string errorOf(const std::string& content) {
    try {
        parseKioskConfig(content, "/etc/rosto/kiosk.conf");
    } catch (const core::InputError& e) {
        return e.what();
    }
    return "no error";
}

TEST(KioskConfig, TheShippedFileRunsTheBankScriptBesideIt) {
    const std::string file = std::string(ROSTO_SOURCE_CONFIG_DIR) + "/kiosk.conf";
    std::ifstream in(file);
    std::stringstream content;
    content << in.rdbuf();
    const KioskConfig c = parseKioskConfig(content.str(), file);
    EXPECT_EQ(c.script, std::filesystem::path(ROSTO_SOURCE_CONFIG_DIR) / "scripts/banco.yaml");
    EXPECT_TRUE(std::filesystem::is_regular_file(c.script));
    EXPECT_EQ(c.presenter, "");
    EXPECT_EQ(c.volumeLevel, 6);
}

TEST(KioskConfig, AbsoluteScriptsStayAndAPresenterFolderIsKept) {
    const KioskConfig c = parseKioskConfig(
        "script /srv/roteiros/voo.yaml\npresenter /srv/rostos/marta\n", "/etc/rosto/kiosk.conf");
    EXPECT_EQ(c.script, "/srv/roteiros/voo.yaml");
    EXPECT_EQ(c.presenter, "/srv/rostos/marta");
    EXPECT_EQ(c.volumeLevel, 0);
}

TEST(KioskConfig, TheSystemStoreAndAProxyOnlyWhenSaidSo) {
    KioskConfig c = parseKioskConfig("script a.yaml\nhost https://h:8443\nhost_ca ca.pem\n",
                                     "/etc/rosto/kiosk.conf");
    EXPECT_FALSE(c.hostSystemCa);
    EXPECT_EQ(c.hostCa, "/etc/rosto/ca.pem");
    EXPECT_EQ(c.hostProxy, "");
    c = parseKioskConfig("script a.yaml\nhost_ca system\nhost_proxy http://p:3128\n",
                         "/etc/rosto/kiosk.conf");
    EXPECT_TRUE(c.hostSystemCa);
    EXPECT_EQ(c.hostCa, "");
    EXPECT_EQ(c.hostProxy, "http://p:3128");
}

TEST(KioskConfig, MistakesNameTheFileTheLineAndWhatWasExpected) {
    EXPECT_THAT(errorOf("script a.yaml\nvolume 9\n"),
                HasSubstr("/etc/rosto/kiosk.conf:2: volume: expected a whole number from 1 to 8, "
                          "found '9'"));
    EXPECT_THAT(errorOf("script a.yaml\nvolume 2.5"), HasSubstr("kiosk.conf:2: volume"));
    EXPECT_THAT(errorOf("script a.yaml\nscript b.yaml"), HasSubstr(":2: script: given twice"));
    EXPECT_THAT(errorOf("script a.yaml\nvoz f3"), HasSubstr(":2: unknown key 'voz'"));
    EXPECT_THAT(errorOf("script"), HasSubstr(":1: expected 'KEY VALUE'"));
    const std::string huge = errorOf("script " + std::string(2000000, 'a') + "\n");
    EXPECT_THAT(huge, HasSubstr(":1: 'script': a line of 2000006 bytes; a key or a value has at "
                                "most 4096"));
    EXPECT_LT(huge.size(), 400u);
    EXPECT_THAT(errorOf("; nothing\nvolume 3\n"), HasSubstr("no 'script FILE' line"));
}

}  // namespace
}  // namespace rosto::kiosk
