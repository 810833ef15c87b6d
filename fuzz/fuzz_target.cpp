// The libFuzzer entry point of one target; MOWERSIM_FUZZ_TARGET names it (fuzz/CMakeLists.txt
// builds this file once per target). A clean refusal is a normal return; anything else
// (another exception, a crash, a sanitizer report, a leak) ends the run with the input saved.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fuzz/feed.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  mowersim::fuzz::feed(MOWERSIM_FUZZ_TARGET,
                       std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
