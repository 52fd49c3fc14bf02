// What a terminal's host answers, and what `rosto demo-host` is sent: JSON from another machine.
// Neither reader throws: a body that is not a message is an error answer (or a refused request)
// that says why.
#include <cstdlib>

#include "fuzz.hpp"
#include "rosto/host/host_protocol.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string body(rosto::fuzz::bytesOf(data, size));
    const rosto::dialogue::HostAnswer answer = rosto::host::answerFromJson(body);
    if (answer.outcome == "error" && answer.problem.empty()) {
        std::abort();  // an error the log could not explain
    }
    std::string problem;
    if (!rosto::host::requestFromJson(body, problem) && problem.empty()) {
        std::abort();
    }
    return 0;
}
