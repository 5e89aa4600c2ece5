// The LIGGGHTS dump reader (dem.bed particles.from_file): a frame, or a runtime_error naming the
// file and line.

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "expected.hpp"
#include "ptdoe/dem/packing.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto state = ptdoe::dem::parse_liggghts_dump(std::string(reinterpret_cast<const char*>(data), size), "fuzz.txt");
    if (state.placements.empty() || state.placements.size() != state.velocities.size()) std::abort();
    for (const auto& p : state.placements) {
      if (!(p.radius > 0.0) || !std::isfinite(p.centre.x + p.centre.y + p.centre.z)) std::abort();
    }
  } catch (const std::runtime_error&) {
  } catch (const std::exception& error) {
    ptdoe::fuzz::unexpected(error);
  }
  return 0;
}
