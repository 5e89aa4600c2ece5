// The scene-file reader (doe sim, doe calibrate): a scene or a located ValidationError.

#include <cstdint>
#include <string>

#include "expected.hpp"
#include "ptdoe/doe/commands.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    ptdoe::doe::parse_scene(std::string(reinterpret_cast<const char*>(data), size), "fuzz.yaml");
  } catch (const ptdoe::sim::ValidationError&) {
  } catch (const std::exception& error) {
    ptdoe::fuzz::unexpected(error);
  }
  return 0;
}
