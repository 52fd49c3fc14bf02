#pragma once

// libcurl's own memory (the request it builds, with the slots in it; its upload and header
// buffers) wiped before it is given back, so that no customer's value survives a call in the
// process's free memory: libcurl's allocation callbacks (curl_global_init_mem), set once before
// any other use of libcurl.

#include <functional>
#include <string_view>

namespace rosto::host::curl_memory {

// curl_global_init with the wiping callbacks; once per process, before any curl handle.
void start();

// For tests: `watch` sees each block libcurl gives back, before it is wiped (`wiped` false) and
// after (`wiped` true); an empty function stops watching.
void watchFreedBlocks(std::function<void(std::string_view block, bool wiped)> watch);

}  // namespace rosto::host::curl_memory
