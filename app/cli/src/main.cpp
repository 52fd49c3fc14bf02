#include <unistd.h>

#include <iostream>
#include <string>
#include <vector>

#include "rosto/cli/cli.hpp"

int main(int argc, char** argv) {
    const std::vector<std::string> args(argv + 1, argv + argc);
    return rosto::cli::runCli(args, std::cin, std::cout, std::cerr, ::isatty(STDERR_FILENO) == 1);
}
