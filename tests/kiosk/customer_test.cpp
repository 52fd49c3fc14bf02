// Every customer can finish: on each shipped script and each screen shape, a customer who only
// touches (finger events, where --print-layout says the controls are) and one who only presses
// keys (a PIN pad's digits and command keys, an ATM's side keys, a keyboard's letters for a
// code) each visit every node of the script, and at every question type a wrong answer first,
// correct a slip with Corrigir and confirm.

#include <gtest/gtest.h>

#include <gmock/gmock.h>

#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include "kiosk/kiosk_harness.hpp"

namespace rosto::kiosk {
namespace {

// Where --print-layout puts each element of each screen, by node, element and label.
struct PrintedLayout {
    std::map<std::tuple<std::string, std::string, std::string>, ui::Rect> at;

    explicit PrintedLayout(const std::string& text) {
        std::istringstream lines(text);
        for (std::string line; std::getline(lines, line);) {
            std::istringstream fields(line);
            std::string node, element, label, x, y, w, h;
            std::getline(fields, node, '\t');
            std::getline(fields, element, '\t');
            std::getline(fields, label, '\t');
            fields >> x >> y >> w >> h;
            at[{node, element, label}] = {std::stoi(x), std::stoi(y), std::stoi(w), std::stoi(h)};
        }
    }
    const ui::Rect* find(const std::string& node, const std::string& element,
                         const std::string& label) const {
        const auto i = at.find({node, element, label});
        return i == at.end() ? nullptr : &i->second;
    }
};

enum class Hands { Touch, Keys };

struct Shape {
    const char* name;
    int width, height;
};
const Shape kShapes[] = {{"portrait", 1080, 1920},
                         {"landscape", 1920, 1080},
                         {"atm43", 1024, 768},
                         {"atm54", 1280, 1024}};

// A right answer and a wrong one for each kind of question, typed as a customer would.
// What the demo customer types: the table's answer, so the two never disagree.
std::string rightAnswer(const dialogue::Ask& ask) {
    return dialogue::demoAnswerOf(ask);
}

std::string wrongAnswer(const dialogue::Ask& ask) {
    switch (ask.kind) {
        case dialogue::InputKind::Cpf:
            return "52998224700";  // its check digits do not match
        case dialogue::InputKind::Date:
            return "31022026";  // no 31 February
        case dialogue::InputKind::DayOfMonth:
            return "32";
        case dialogue::InputKind::Code:
            return rightAnswer(ask).substr(1);  // one character short
        case dialogue::InputKind::YesNo:
        case dialogue::InputKind::Digits:
        case dialogue::InputKind::Money:
            break;
    }
    if (ask.length > 0) {
        return rightAnswer(ask).substr(1);
    }
    return ask.min && *ask.min > 0 ? std::to_string(*ask.min - 1) : std::to_string(*ask.max + 1);
}

class Customer {
  public:
    Customer(Harness& h, Hands hands, const std::string& layout)
        : h_(h), hands_(hands), printed_(layout) {
        for (const auto& n : h.dialogue.nodes) {
            all_.insert(n.name);
        }
    }

    // Acts until every node has been seen and the session is back on the welcome screen.
    void visitEveryNode() {
        for (int action = 0; action < 400; ++action) {
            noteWhatIsShown();
            if (visited_ == all_ && h_.kiosk->engine().onWelcomeScreen() && action > 0) {
                return;
            }
            ASSERT_NO_FATAL_FAILURE(act());
        }
        ADD_FAILURE() << "did not visit every node in 400 actions";
    }

    std::set<std::string> visited_, all_;
    std::set<std::string> refused_, corrected_, confirmed_;  // questions, by node

  private:
    const dialogue::Reply& reply() const { return h_.kiosk->shownReply(); }

    void noteWhatIsShown() {
        for (const auto& n : reply().entered) {
            visited_.insert(n);
        }
    }

    // The screen's name in the printed layout.
    std::string screenName() const {
        if (h_.kiosk->engine().onWelcomeScreen()) {
            return "welcome";
        }
        const dialogue::Node* n = h_.dialogue.find(reply().node);
        const bool readBack = n != nullptr && n->ask && !reply().input && !reply().choices.empty();
        return readBack ? reply().node + ":confirmar" : reply().node;
    }

    // Waits for the attendant to finish (the customer listens) and for the terminal's systems
    // to answer, then for the frame to show it.
    void waitForTheScreen() {
        h_.stepUntil(
            [&] {
                noteWhatIsShown();  // a call's screen comes and goes while the customer waits
                return !h_.kiosk->speaking() && !h_.kiosk->preparing() &&
                       !h_.kiosk->engine().awaitedCall();
            },
            90, 0.25);
        h_.step();
    }

    void touch(const std::string& element, const std::string& label) {
        const ui::Rect* r = printed_.find(screenName(), element, label);
        ASSERT_NE(r, nullptr) << screenName() << " has no " << element << " '" << label << "'";
        // the printed layout is the one shown
        bool shown = false;
        for (const auto& b : h_.kiosk->lastFrame().buttons) {
            shown = shown || (b.rect.x == r->x && b.rect.y == r->y && b.rect.width == r->width);
        }
        ASSERT_TRUE(shown || element == "face") << screenName() << ": " << label;
        const std::string before = shownNow();
        h_.kiosk->display().simulateTouchAt(r->x + r->width / 2, r->y + r->height / 2);
        h_.step();
        if (shownNow() != before) {
            secondTapOnTheNewScreen(*r);
        }
    }

    // What the screen is: its node, kind and words.
    std::string shownNow() const {
        return reply().node + "|" + std::to_string(static_cast<int>(reply().screen)) + "|" +
               reply().caption;
    }

    // A double tap: the hand's second tap, 250 ms after the first, on the screen the first one
    // brought presses nothing and cuts nothing short, whatever is now under the finger.
    void secondTapOnTheNewScreen(const ui::Rect& r) {
        const std::string brought = shownNow();
        const bool speaking = h_.kiosk->speaking() || h_.kiosk->preparing();
        h_.stepUntil([] { return false; }, 0.25 - 1.0 / 60);
        if (shownNow() != brought) {
            return;  // a call's answer came meanwhile: no longer the screen the tap brought
        }
        std::string under = "nothing";
        for (const auto& b : h_.kiosk->lastFrame().buttons) {
            under = b.rect.contains(r.x + r.width / 2, r.y + r.height / 2) ? b.label : under;
        }
        h_.kiosk->display().simulateTouchAt(r.x + r.width / 2, r.y + r.height / 2);
        h_.step();
        EXPECT_EQ(shownNow(), brought) << "a double tap pressed " << under;
        if (speaking) {
            EXPECT_TRUE(h_.kiosk->speaking() || h_.kiosk->preparing())
                << "a double tap cut short: " << brought;
        }
        ++doubleTaps_;
        doubleTapsOnAControl_ += under != "nothing" ? 1 : 0;
    }

  public:
    int doubleTaps_ = 0, doubleTapsOnAControl_ = 0;

  private:
    void press(ui::Key key) {
        h_.kiosk->display().simulateKey(key);
        h_.step();
    }

    void typeOne(char c) {
        if (hands_ == Hands::Touch) {
            touch("key", std::string(1, c));
        } else if (c >= 'A' && c <= 'Z') {
            h_.kiosk->display().simulateLetter(c);
            h_.step();
        } else {
            press(ui::digitKey(c - '0'));
        }
    }
    void correctOne() {
        hands_ == Hands::Touch ? touch("key", "Corrigir") : press(ui::Key::Backspace);
    }
    void confirm() { hands_ == Hands::Touch ? touch("key", "Confirmar") : press(ui::Key::Enter); }

    // The option at `index` of the screen: touched, or by keys its script key (portrait) or the
    // side key of its row (the screens beside an ATM's side keys).
    void choose(size_t index) {
        const dialogue::Choice& c = reply().choices.at(index);
        if (hands_ == Hands::Touch) {
            return touch("option", c.label);
        }
        const ui::Layout& l = h_.kiosk->layout();
        if (l.orientation == ui::Orientation::Landscape) {
            for (int side = 0; side < ui::kSideKeys; ++side) {
                if (l.sideKeyOption[static_cast<size_t>(side)] == static_cast<int>(index)) {
                    return press(ui::sideKey(side));
                }
            }
        }
        ASSERT_EQ(c.key.size(), 1u);
        press(ui::digitKey(c.key[0] - '0'));
    }

    // A wrong answer refused, a slip corrected, the right answer confirmed.
    void answer(const dialogue::Node& n) {
        const dialogue::Ask& ask = *n.ask;
        if (!refused_.count(n.name)) {
            const std::string wrong = wrongAnswer(ask);
            for (const char c : wrong) {
                typeOne(c);
            }
            // a number short of its places or out of its range cannot be whole: Confirmar stays
            // grey and the customer corrects it; what is whole but wrong (a CPF's check digits,
            // 31 February, day 32) is sent and refused
            const bool cannotBeWhole =
                ask.kind == dialogue::InputKind::Code || ask.kind == dialogue::InputKind::Digits;
            if (hands_ == Hands::Touch && cannotBeWhole) {
                const ui::ButtonView* confirmar =
                    buttonLabelled(h_.kiosk->lastFrame(), "Confirmar");
                ASSERT_NE(confirmar, nullptr);
                EXPECT_FALSE(confirmar->enabled) << n.name << ": '" << wrong << "' sent by touch";
                for (size_t i = 0; i < wrong.size(); ++i) {
                    correctOne();
                }
            } else {
                confirm();
                waitForTheScreen();
                ASSERT_EQ(reply().node, n.name) << "a wrong answer keeps the question";
            }
            ASSERT_TRUE(h_.kiosk->lastFrame().entry.has_value());
            EXPECT_EQ(*h_.kiosk->lastFrame().entry, "") << "the entry is empty again";
            refused_.insert(n.name);
        }
        const std::string right = rightAnswer(ask);
        typeOne(right[0] == '9' ? '8' : '9');  // a slip…
        correctOne();                          // …corrected
        corrected_.insert(n.name);
        for (const char c : right) {
            typeOne(c);
        }
        confirm();
    }

    // The option that leads nearest to a node not yet seen (or to an end, once all are).
    size_t bestChoice(const dialogue::Node& n) const {
        size_t best = 0;
        int bestSteps = 1 << 30;
        for (size_t i = 0; i < reply().choices.size(); ++i) {
            if (!reply().choices[i].available) {
                continue;  // greyed: a touch on it does nothing
            }
            std::string to;
            for (const auto& o : n.options) {
                to = o.key == reply().choices[i].key ? o.next : to;
            }
            const int steps = to.empty() ? 1 << 20 : stepsToNew(to);
            if (steps < bestSteps) {
                best = i;
                bestSteps = steps;
            }
        }
        return best;
    }

    int stepsToNew(const std::string& from) const {
        std::map<std::string, int> steps{{from, 0}};
        std::vector<std::string> queue{from};
        for (size_t i = 0; i < queue.size(); ++i) {
            const dialogue::Node* n = h_.dialogue.find(queue[i]);
            if (n == nullptr) {
                continue;
            }
            if (!visited_.count(n->name) || (visited_ == all_ && n->end)) {
                return steps[n->name];
            }
            std::vector<std::string> next;
            for (const auto& o : n->options) {
                next.push_back(o.next);
            }
            if (!n->next.empty()) {
                next.push_back(n->next);
            }
            for (const auto& [outcome, to] : n->on) {  // the host's answers come in turn
                next.push_back(to);
            }
            for (const auto& to : next) {
                if (!steps.count(to)) {
                    steps[to] = steps[n->name] + 1;
                    queue.push_back(to);
                }
            }
        }
        return 1 << 20;
    }

    void act() {
        waitForTheScreen();
        noteWhatIsShown();
        if (h_.kiosk->engine().onWelcomeScreen()) {
            return hands_ == Hands::Touch ? touch("face", "") : press(ui::Key::Digit5);
        }
        const dialogue::Node* n = h_.dialogue.find(reply().node);
        ASSERT_NE(n, nullptr) << reply().node;
        if (reply().screen == dialogue::Reply::Screen::Handoff) {
            return hands_ == Hands::Touch ? touch("option", "Voltar ao início")
                                          : press(ui::Key::Digit0);
        }
        if (n->ask && !reply().input && !reply().choices.empty()) {  // the read-back: Sim
            confirmed_.insert(n->name);
            return choose(0);
        }
        if (n->ask && reply().choices.empty()) {
            return answer(*n);
        }
        for (const auto& c : reply().choices) {  // a time taken meanwhile: greyed where it was
            if (!c.available) {
                const ui::ButtonView* b = buttonLabelled(h_.kiosk->lastFrame(), c.label);
                ASSERT_NE(b, nullptr) << c.label;
                EXPECT_FALSE(b->enabled) << n->name << ": " << c.label;
                ++greyedSeen_;
            }
        }
        if (reply().wayBack) {  // a way back on every menu past the start, by touch and by key
            EXPECT_NE(printed_.find(screenName(), "key", "Cancelar"), nullptr) << n->name;
            if (reply().choices.size() + 2 <= dialogue::kMaxOptions) {
                EXPECT_NE(printed_.find(screenName(), "option", "Voltar"), nullptr) << n->name;
            }
        }
        if (reply().previous && !wentBack_.count(n->name)) {
            wentBack_.insert(n->name);
            hands_ == Hands::Touch ? touch("option", "Voltar") : press(ui::Key::Backspace);
            waitForTheScreen();
            const dialogue::Node* before = h_.dialogue.find(reply().node);
            ASSERT_NE(before, nullptr);
            EXPECT_NE(before->name, n->name) << "Voltar leaves " << n->name;
            EXPECT_TRUE(before->ask || !before->options.empty())
                << n->name << ": back to a question, not to " << before->name;
            return;
        }
        if (n->ask) {  // a small range, on buttons
            refused_.insert(n->name);
            corrected_.insert(n->name);
            return choose(reply().choices.size() - 1);
        }
        choose(bestChoice(*n));
    }

  public:
    std::set<std::string> wentBack_;  // menus left by Voltar
    int greyedSeen_ = 0;              // options shown taken

  private:
    Harness& h_;
    Hands hands_;
    PrintedLayout printed_;
};

using Case = std::tuple<const char*, Shape, Hands>;

class EveryCustomerFinishes : public ::testing::TestWithParam<Case> {};

TEST_P(EveryCustomerFinishes, VisitingEveryNodeAndAnsweringEveryQuestion) {
    const auto [scriptName, shape, hands] = GetParam();
    Harness h(scriptName, shape.width, shape.height);
    std::ostringstream layout;
    printLayout(h.dialogue, test::shippedWording(), presenter(),
                screenOf(shape.width, shape.height, 0), layout);
    Customer customer(h, hands, layout.str());
    customer.visitEveryNode();
    EXPECT_EQ(customer.visited_, customer.all_);
    EXPECT_FALSE(customer.wentBack_.empty()) << "Voltar tried on some menu";
    if (std::string(scriptName) == "clinica.yaml") {
        EXPECT_GT(customer.greyedSeen_, 0) << "the time taken meanwhile, greyed";
    }
    if (hands == Hands::Touch) {
        EXPECT_GT(customer.doubleTapsOnAControl_, 0) << customer.doubleTaps_ << " double taps";
    }
    for (const auto& n : h.dialogue.nodes) {
        if (n.ask) {
            EXPECT_TRUE(customer.refused_.count(n.name)) << n.name << ": a wrong answer refused";
            EXPECT_TRUE(customer.corrected_.count(n.name)) << n.name << ": a slip corrected";
            if (n.ask->confirm) {
                EXPECT_TRUE(customer.confirmed_.count(n.name)) << n.name << ": confirmed";
            }
        }
    }
    EXPECT_GE(h.kiosk->passes(), 1);
}

std::string caseName(const ::testing::TestParamInfo<Case>& info) {
    std::string script = std::get<0>(info.param);
    script = script.substr(0, script.find('.'));
    return script + "_" + std::get<1>(info.param).name +
           (std::get<2>(info.param) == Hands::Touch ? "_touch" : "_keys");
}

INSTANTIATE_TEST_SUITE_P(
    ShippedScripts, EveryCustomerFinishes,
    ::testing::Combine(::testing::Values("banco.yaml", "aeroporto.yaml", "clinica.yaml"),
                       ::testing::ValuesIn(kShapes), ::testing::Values(Hands::Touch, Hands::Keys)),
    caseName);

// A customer who cannot see the screen: spoken navigation turned on with its key, then every
// decision from the words heard alone ("Para Saldo, tecle 1.", "6 números. Digite e tecle
// Confirmar"), by keys alone; the privacy curtain keeps the face and the words off the glass.
class ListeningCustomer : public ::testing::TestWithParam<const char*> {};

struct Heard {
    std::vector<std::string> keys;  // "Para X, tecle K." in the order said
    std::string expected;           // what an entry expects, when one is asked for
};

Heard whatWasSaid(const std::string& said) {
    Heard h;
    static const std::regex option(R"(Para [^,]+, tecle (\d)\.)");
    for (std::sregex_iterator i(said.begin(), said.end(), option), end; i != end; ++i) {
        h.keys.push_back((*i)[1]);
    }
    static const std::regex numbers(R"(Tecle ((\d)(, \d)*( ou \d)?)\.)");
    std::smatch list;
    if (h.keys.empty() && std::regex_search(said, list, numbers)) {
        const std::string keys = list[1];
        for (const char c : keys) {
            if (c >= '0' && c <= '9') {
                h.keys.push_back(std::string(1, c));
            }
        }
    }
    static const std::regex entry(R"(([^.]*)\. Digite e tecle Confirmar)");
    std::smatch m;
    if (std::regex_search(said, m, entry)) {
        h.expected = m[1];
    }
    return h;
}

// An answer for what was heard to be expected.
std::string answerFor(const std::string& expected) {
    std::smatch m;
    if (expected.find("CPF") != std::string::npos) {
        return "52998224725";
    }
    if (expected.find("mês e ano") != std::string::npos) {
        return "18122026";
    }
    if (expected.find("dia do mês") != std::string::npos) {
        return "15";
    }
    if (std::regex_search(expected, m, std::regex(R"((\d+) letras ou números)"))) {
        return std::string("XK7P2QAB").substr(0, std::stoul(m[1]));
    }
    if (std::regex_search(expected, m, std::regex(R"((\d+) números)"))) {
        return std::string("246813579024681357").substr(0, std::stoul(m[1]));
    }
    if (std::regex_search(expected, m, std::regex(R"(de (\d+) a)"))) {
        return m[1];
    }
    return "1";
}

TEST_P(ListeningCustomer, ReachesAnEndByEarAloneBehindThePrivacyCurtain) {
    Harness h(GetParam(), 1920, 1080);
    h.step();
    h.press("SpokenNavigation");
    int curtainBreaches = 0;
    // until the attendant has finished (and the terminal's systems answered), the curtain
    // checked each frame
    const auto listen = [&] {
        for (int i = 0; i < 2000 && (h.kiosk->speaking() || h.kiosk->preparing() ||
                                     h.kiosk->engine().awaitedCall() || i < 2);
             ++i) {
            h.step(0.1);
            const ui::Frame& f = h.kiosk->lastFrame();
            if (h.kiosk->passes() == 0 &&
                (f.face != nullptr || !f.caption.empty() || !f.buttons.empty() || !f.curtain)) {
                ++curtainBreaches;
            }
        }
    };
    listen();
    EXPECT_THAT(h.kiosk->said(), ::testing::HasSubstr("Navegação por voz ligada"));
    // the dark glass presses nothing: a hand resting on it does not start a session
    h.touch(h.kiosk->layout().face);
    h.step();
    EXPECT_TRUE(h.kiosk->engine().onWelcomeScreen()) << "a touch through the curtain";
    std::map<std::string, int> heardBefore;  // a screen heard again: the next of its options
    int actions = 0;
    for (; actions < 150 && h.kiosk->passes() == 0; ++actions) {
        const std::string said = h.kiosk->said();
        const Heard heard = whatWasSaid(said);
        if (said.find("Tecle qualquer número") != std::string::npos) {
            h.press("5");
        } else if (!heard.expected.empty()) {
            for (const char c : answerFor(heard.expected)) {
                if (c >= 'A' && c <= 'Z') {
                    h.kiosk->display().simulateLetter(c);
                } else {
                    h.press(std::string(1, c));
                }
                h.step();
            }
            h.press("Enter");
        } else if (said.find("tecle zero") != std::string::npos) {
            h.press("0");
        } else if (!heard.keys.empty()) {
            const int n = heardBefore[h.kiosk->engine().currentNode()]++;
            h.press(heard.keys[static_cast<size_t>(n) % heard.keys.size()]);
        } else {
            ADD_FAILURE() << "nothing to do after hearing: " << said;
            break;
        }
        listen();
    }
    EXPECT_GE(h.kiosk->passes(), 1) << "no end reached in " << actions << " actions";
    EXPECT_EQ(curtainBreaches, 0) << "frames that showed the session through the curtain";
    EXPECT_FALSE(h.kiosk->lastFrame().curtain) << "the next customer sees the screen again";
}

INSTANTIATE_TEST_SUITE_P(ShippedScripts, ListeningCustomer,
                         ::testing::Values("banco.yaml", "aeroporto.yaml", "clinica.yaml"));

}  // namespace
}  // namespace rosto::kiosk
