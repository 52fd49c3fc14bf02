// The shipped scripts: clean, fully visited by their transcripts, and every sentence they
// can say speakable by the real speech path.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>
#include <sstream>

#include "rosto/core/file_io.hpp"
#include "rosto/core/text.hpp"
#include "rosto/dialogue/engine.hpp"
#include "rosto/dialogue/session.hpp"
#include "rosto/synth/phonetic_tables.hpp"
#include "rosto/synth/viseme_track.hpp"
#include "support/speech.hpp"
#include "support/wording.hpp"

namespace rosto::dialogue {
namespace {

const std::string kScripts = std::string(ROSTO_SOURCE_CONFIG_DIR) + "/scripts/";

class ShippedScript : public ::testing::TestWithParam<std::string> {
  protected:
    LoadResult load() const { return loadScript(kScripts + GetParam() + ".yaml"); }

    // Every reply of the script's transcript (tests/dialogue/transcripts/NAME.events), the
    // greeting first, at `hour`.
    std::vector<Reply> replay(const Script& script, int hour) const {
        Session session(script, test::shippedWording(), [hour] { return hour; });
        std::vector<Reply> replies{session.begin()};
        std::istringstream lines(core::readFile(std::string(ROSTO_TEST_DATA_DIR) +
                                                "/../dialogue/transcripts/" + GetParam() +
                                                ".events"));
        std::string line;
        while (std::getline(lines, line)) {
            const std::string action(core::text::trim(line));
            if (!action.empty() && action[0] != '#') {
                if (session.act(action)) {  // a call's reply, then its answer's
                    replies.insert(replies.end(), session.steps().begin(), session.steps().end());
                }
            }
        }
        return replies;
    }
};

TEST_P(ShippedScript, HasNoErrorAndNoWarning) {
    const LoadResult r = load();
    for (const auto& d : r.diagnostics) {
        ADD_FAILURE() << d.format();
    }
    ASSERT_TRUE(r.ok());
    EXPECT_GE(r.script->nodes.size(), 12u);
    bool handoff = false;
    bool input = false;
    bool timeouts = false;
    for (const auto& n : r.script->nodes) {
        handoff = handoff || n.handoff;
        input = input || (n.ask && !n.nomatch.empty());
        timeouts = timeouts || !n.noinput.empty();
    }
    EXPECT_TRUE(handoff && input && timeouts) << "a hand-off, validated input, re-prompts";
}

TEST_P(ShippedScript, ItsTranscriptVisitsEveryNode) {
    const LoadResult r = load();
    ASSERT_TRUE(r.ok());
    std::set<std::string> visited;
    for (const Reply& reply : replay(*r.script, 10)) {
        visited.insert(reply.entered.begin(), reply.entered.end());
    }
    for (const auto& n : r.script->nodes) {
        EXPECT_TRUE(visited.count(n.name)) << "the transcript never reaches '" << n.name << "'";
    }
}

// Every sentence a script can produce, with its demo values filled in (and a typed value in
// every slot), goes through the normaliser and eSpeak NG and yields phones the viseme tables
// accept.
TEST_P(ShippedScript, EverySentenceIsSpeakable) {
    const LoadResult r = load();
    ASSERT_TRUE(r.ok());
    const auto tables = synth::PhoneticTables::load(std::string(ROSTO_SOURCE_CONFIG_DIR) +
                                                    "/phonetics/pt-br.visemes");
    auto speech = test::speech();
    // The replies of the transcript: placeholders rendered by the engine itself, the slots
    // filled by the customer's actions on the way.
    std::set<std::string> said;
    for (const Reply& reply : replay(*r.script, 15)) {
        if (!reply.say.empty()) {
            said.insert(reply.say);
        }
    }
    // and the sentences that need no slot, each alternative, as written
    for (const auto& n : r.script->nodes) {
        for (const Speech* s : {&n.say, &n.noinput, &n.nomatch}) {
            for (const auto& text : s->alternatives) {
                if (text.find('{') == std::string::npos) {
                    said.insert(text);
                }
            }
        }
    }
    said.insert(test::shippedWording().moreTime);
    said.insert(test::shippedWording().goodbye);
    EXPECT_GE(said.size(), 20u);
    for (const auto& text : said) {
        EXPECT_EQ(text.find('{'), std::string::npos) << "unrendered: " << text;
        try {
            const synth::Utterance u = speech.speak(text);
            const auto track = synth::buildVisemeTrack(u.phones, tables);
            EXPECT_GT(track.phones.size(), 2u) << text;
        } catch (const std::exception& e) {
            ADD_FAILURE() << "'" << text << "': " << e.what();
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Config, ShippedScript,
                         ::testing::Values("banco", "aeroporto", "clinica", "recarga"));

}  // namespace
}  // namespace rosto::dialogue
