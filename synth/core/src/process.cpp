#include "rosto/core/process.hpp"

#include <fstream>

namespace rosto::core {

double processStatusKb(const std::string& field) {
    std::ifstream status("/proc/self/status");
    std::string name;
    while (status >> name) {
        double kb = 0;
        if (name == field + ":" && status >> kb) {
            return kb;
        }
    }
    return 0;
}

}  // namespace rosto::core
