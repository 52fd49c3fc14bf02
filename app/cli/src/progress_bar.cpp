#include "progress_bar.hpp"

#include <ostream>
#include <string>

namespace rosto::cli {

std::function<void(double)> progressBar(std::ostream& terminal, double durationMs) {
    if (durationMs < 3000) {
        return {};
    }
    return [&terminal, last = -1](double done) mutable {
        const int percent = static_cast<int>(done * 100);
        if (percent == last) {
            return;
        }
        last = percent;
        const int filled = percent * 30 / 100;
        terminal << "\r  exporting [" << std::string(static_cast<size_t>(filled), '#')
                 << std::string(static_cast<size_t>(30 - filled), '.') << "] "
                 << (percent < 10    ? "  "
                     : percent < 100 ? " "
                                     : "")
                 << percent << '%' << (percent == 100 ? "\n" : "") << std::flush;
    };
}

}  // namespace rosto::cli
