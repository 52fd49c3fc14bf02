#pragma once

// A dialogue script: what the attendant says and shows, node by node, as an operator writes it
// in YAML (docs/dialogue-scripts.md). Loaded and checked in full before it runs.

#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "rosto/core/clock.hpp"
#include "rosto/core/colour.hpp"
#include "rosto/dialogue/mood.hpp"

namespace rosto::dialogue {

// Where something was written: 1-based line and column of the script (or its data file).
struct Position {
    std::string file;
    int line = 0;
    int column = 0;
};

struct Diagnostic {
    enum class Severity { Error, Warning };
    Severity severity = Severity::Error;
    Position at;
    std::string message;

    // "file:line:column: error: message", as compilers write it.
    std::string format() const;
};

// Speech with alternatives, said in turn so a repeated prompt is not word for word the same.
struct Speech {
    std::vector<std::string> alternatives;
    std::vector<Position> at;  // of each alternative
    // where each alternative's lines begin in the file: (offset into the text, its place), so
    // that a problem inside a folded `>-` text is reported where it is written
    std::vector<std::vector<std::pair<size_t, Position>>> lines;
    bool empty() const { return alternatives.empty(); }
    // The place of byte `offset` of alternative `i`.
    Position placeOf(size_t i, size_t offset) const;
};

struct Option {
    std::string key;  // the keypad digit (also the side key of its position)
    std::string label;
    std::string next;
    std::map<std::string, std::string> set;  // slots the choice fills ("especialidade: Pediatria")
    Position at;
    Position nextAt;
};

// Money: typed in centavos from the right, as a POS terminal does; kept and sent as "30.00".
enum class InputKind { Digits, Cpf, Date, DayOfMonth, YesNo, Code, Money };

struct Ask {
    std::string slot;
    InputKind kind = InputKind::Digits;
    int length = 0;                // digits and code: exact length (0: any, within min/max digits)
    std::optional<long long> min;  // digits: value range; money: in centavos ("4,40" → 440)
    std::optional<long long> max;
    bool secret = false;    // never shown, logged or read back in full
    bool confirm = false;   // read the value back and ask Sim / Não
    bool kindKnown = true;  // false: its kind was misspelled (reported; nothing else is checked)
    Position at;
};

struct Timeouts {
    core::Seconds reprompt{12};
    core::Seconds moreTime{30};
    core::Seconds reset{60};  // 30 s to answer "Precisa de mais tempo?" (WCAG 2.2.1 asks 20)
    // how long a hand-off screen waits for the person called (the customer told "Aguarde
    // aqui" must not find the welcome screen a minute later), reassured every more_time_s
    core::Seconds handoff{300};
};

// A question to the terminal's own systems (the bank's host, the airline's, the clinic's), or a
// wait for one of its devices (the card reader, the printer): the host answers with an outcome
// and values (docs/host-api.md). `ok` goes to the node's next; other outcomes by `on`; every
// call has an `error` way (the script's, or the attendant's apology and the hand-off).
struct Call {
    enum class Kind { Call, Wait };
    Kind kind = Kind::Call;
    std::string service;
    std::vector<std::string> send;     // slots sent to the host
    std::vector<std::string> receive;  // values (or lists) an `ok` answer must bring
    std::vector<std::string> secret;   // of those, the ones masked as a typed secret is
    core::Seconds timeout{8};
    bool idempotent = false;  // a retry after a lost connection changes nothing
    // false for a step that commits money: Cancelar is greyed while it runs, the host finishes
    bool cancellable = true;
    Position at;
    Position cancelAt;
};

// The ways a call ends that the host did not name: the kiosk's own.
inline constexpr const char* kOutcomeOk = "ok";
inline constexpr const char* kOutcomeError = "error";      // the host said so; and every fallback
inline constexpr const char* kOutcomeTimeout = "timeout";  // no answer within timeout_s
inline constexpr const char* kOutcomeUnreachable = "unreachable";  // no connection: not done
inline constexpr const char* kOutcomeInvalid = "invalid";          // an answer against the contract
inline constexpr const char* kOutcomeCancelled = "cancelled";      // the customer's Cancelar

// What the demo data answers for a service (the offline kiosk and `rosto demo-host`): the first
// answer whose `when` matches the slots sent, or, when several match, each in turn.
struct DemoAnswer {
    std::map<std::string, std::string> when;
    std::string outcome = "ok";
    std::map<std::string, std::string> values;
    std::map<std::string, std::vector<std::map<std::string, std::string>>> lists;
    core::Seconds delay{0};  // a device's event comes after a while (the notes, the printer)
    Position at;
};

// How a list is said: each item by a template over its fields, at most `sayAtMost` of them
// (the rest only on the screen), joined "…, … e …" (or by `join`: "…; …; e …"); an empty one
// said as `ifEmpty` (default: the wording's list_empty).
struct ListFormat {
    std::string item;
    Position itemAt;
    size_t sayAtMost = 3;
    std::string join;     // "" : ", " (", e " before the last when an item has commas)
    std::string ifEmpty;  // "": the wording's list_empty
    Position at;
};

// A branch on a value (`switch: { on: tipo, cases: { estudante: X }, default: Z }`): a typed
// or chosen slot, or one a call received; the value as the slot keeps it.
struct Switch {
    std::string slot;
    Position slotAt;
    std::map<std::string, std::string> cases;  // value -> node
    std::map<std::string, Position> caseAt;
    std::string otherwise;  // `default`: any other value
    Position otherwiseAt;
    Position at;
};

struct Node {
    std::string name;
    Position at;
    Speech say;
    std::vector<Option> options;
    std::optional<Ask> ask;
    std::optional<Call> call;
    std::map<std::string, std::string> on;  // a call's outcome -> node
    std::map<std::string, Position> onAt;
    // what an outcome other than ok brings (`on: { falha: { next: X, receive: [protocolo] } }`)
    std::map<std::string, std::vector<std::string>> onReceive;
    Position onGiven;
    Speech waitSay;                // said while a call takes long; default: the wording's call_wait
    Speech noinput;                // escalating: the first after the first silence, and so on
    Speech nomatch;                // escalating, for input that does not fit
    std::optional<Switch> branch;  // goes on by a value instead of next
    std::string next;
    Position nextAt;
    std::string fail;  // where to go when the escalating prompts are used up (default: start)
    Position failAt;
    bool handoff = false;
    bool end = false;
    std::optional<Mood> mood;  // the face's while it is shown; none: what the node does says
    bool bargeIn = true;
    // slots whose value, as it is when this node is entered, is no longer to be had this session
    // (a time taken meanwhile): an option that would set it again is shown greyed, not said
    std::vector<std::string> taken;
    Position takenAt;
    std::optional<Timeouts> timeouts;
    // the keys an unknown key of this node probably meant ("nxt" → next): what they would have
    // said is not reported as missing
    std::set<std::string> meantKeys;
};

// The service's own look on the kiosk's screen: its logo beside its name in the header, and its
// colours. Every text the kiosk writes on them must stand out 4.5:1 (the validator checks).
struct Look {
    std::string logo;  // a PNG in the script's folder (an SVG rendered to PNG first); "" none
    Position logoAt;
    std::optional<core::Rgb> primary;     // the buttons and the header, white text on it
    std::optional<core::Rgb> accent;      // an option's key badge, the word being spoken
    std::optional<core::Rgb> background;  // the backdrop, the notices on it
    Position primaryAt, accentAt, backgroundAt;
};

// The texts the kiosk writes on a brand's colours.
inline constexpr core::Rgb kTextOnPrimary{0xFF, 0xFF, 0xFF};
inline constexpr core::Rgb kTextOnAccent{0x1E, 0x24, 0x33};
inline constexpr core::Rgb kTextOnBackground{0x1E, 0x24, 0x33};

struct Script {
    std::string file;
    std::string service;
    std::string presenter = "default";
    Look look;
    double voiceRate = 1.0;
    Timeouts timeouts;
    std::string dataFile;
    std::map<std::string, std::string> data;  // demo values, by name
    std::map<std::string, Position> dataAt;
    std::map<std::string, std::vector<DemoAnswer>> demoAnswers;  // by service
    std::map<std::string, ListFormat> lists;                     // by list name
    std::string start;
    Position startAt;
    std::vector<Node> nodes;

    const Node* find(const std::string& name) const;
    const Timeouts& timeoutsOf(const Node& node) const {
        return node.timeouts ? *node.timeouts : timeouts;
    }
};

// Most options a screen shows: the ATM's eight side keys.
inline constexpr size_t kMaxOptions = 8;
// A button label longer than this does not fit a side-key button in large type.
inline constexpr size_t kMaxLabelCharacters = 28;

// Bounds on what a script may ask of the terminal, so that a mistaken or hostile script is
// refused at once instead of exhausting it. Each is far beyond a real script (the shipped ones
// have 13 to 19 nodes, sentences under 300 characters, files under 6 KB).
inline constexpr size_t kMaxScriptBytes = size_t{1} << 20;
inline constexpr size_t kMaxNodes = 2000;
inline constexpr size_t kMaxAlternatives = 16;         // sentences said in turn by one speech
inline constexpr size_t kMaxSentenceCharacters = 600;  // about 40 s of speech
inline constexpr size_t kMaxNameCharacters = 64;       // node and slot names
// A secret is hinted at by its last two characters only when at least four stay hidden.
inline constexpr size_t kMinSecretToHint = 6;
// A host's answer: values and lists, items per list, and what a list says at most.
inline constexpr size_t kMaxHostValues = 64;
inline constexpr size_t kMaxListItems = 50;
inline constexpr size_t kMaxValueCharacters = 200;
inline constexpr size_t kMaxSpokenItems = 8;
inline constexpr size_t kMaxShownItems = 10;  // of a list, in the caption
inline constexpr double kMaxCallTimeoutS = 300;
// Problems reported of one file; the rest are counted.
inline constexpr size_t kMaxDiagnostics = 100;
// A logo: drawn at most a few hundred pixels high, held in memory as decoded (4 MB at this size).
inline constexpr int kMaxLogoPixels = 1024;  // wide and high

struct LoadResult {
    std::optional<Script> script;  // present when there is no error
    std::vector<Diagnostic> diagnostics;
    bool ok() const { return script.has_value(); }
};

// Reads, parses and validates `file` (and its data file) and reports every problem found.
LoadResult loadScript(const std::filesystem::path& file);
// The same for text already read (`file` names it in diagnostics; the data file, if any, is
// read relative to `folder`).
LoadResult parseScript(const std::string& text, const std::string& file,
                       const std::filesystem::path& folder);

// The validation alone (the loader runs it): references, reachability, ways out, menus,
// speech, placeholders and the slots filled on every path, formats, timeouts.
std::vector<Diagnostic> validate(const Script& script);

}  // namespace rosto::dialogue
