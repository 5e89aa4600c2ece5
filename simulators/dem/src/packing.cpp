#include "ptdoe/dem/packing.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

#include <fmt/format.h>

namespace ptdoe::dem {

double sphere_slab_volume(double c, double r, double z0, double z1) {
  const double a = std::max(z0, c - r), b = std::min(z1, c + r);
  if (b <= a) return 0.0;
  // pi * integral of (r^2 - (z - c)^2) dz from a to b.
  auto primitive = [&](double z) { const double u = z - c; return r * r * u - u * u * u / 3.0; };
  return std::numbers::pi * (primitive(b) - primitive(a));
}

std::vector<Placement> insert_without_overlap(std::vector<double> radii, Vec3 low, Vec3 high, std::mt19937_64& random,
                                              int attempts, bool periodic_y) {
  std::sort(radii.begin(), radii.end(), std::greater<>());
  if (radii.empty()) return {};
  const double cell = 2.0 * radii.front();
  const double length_y = high.y - low.y;
  const long ny = std::max(1L, static_cast<long>(length_y / cell));
  auto key = [&](long ix, long iy, long iz) { return (ix * 73856093L) ^ (iy * 19349663L) ^ (iz * 83492791L); };
  std::unordered_multimap<long, std::size_t> grid;
  std::vector<Placement> placed;
  placed.reserve(radii.size());
  std::size_t failed = 0;
  for (double r : radii) {
    const double y_lo = periodic_y ? low.y : low.y + r, y_hi = periodic_y ? high.y : high.y - r;
    std::uniform_real_distribution<double> ux(low.x + r, high.x - r), uy(y_lo, y_hi), uz(low.z + r, high.z - r);
    if (!(high.x - low.x > 2 * r) || !(high.z - low.z > 2 * r)) throw std::runtime_error("the insertion region is smaller than a particle");
    bool done = false;
    for (int t = 0; t < attempts && !done; ++t) {
      const Vec3 c{ux(random), uy(random), uz(random)};
      const long ix = static_cast<long>(std::floor((c.x - low.x) / cell));
      const long iy = static_cast<long>(std::floor((c.y - low.y) / cell));
      const long iz = static_cast<long>(std::floor((c.z - low.z) / cell));
      bool free = true;
      for (long dz = -1; dz <= 1 && free; ++dz) {
        for (long dy = -1; dy <= 1 && free; ++dy) {
          for (long dx = -1; dx <= 1 && free; ++dx) {
            long jy = iy + dy;
            if (periodic_y) jy = ((jy % ny) + ny) % ny;
            const auto range = grid.equal_range(key(ix + dx, jy, iz + dz));
            for (auto it = range.first; it != range.second && free; ++it) {
              const Placement& q = placed[it->second];
              double gy = q.centre.y - c.y;
              if (periodic_y) gy -= length_y * std::nearbyint(gy / length_y);
              const double gx = q.centre.x - c.x, gz = q.centre.z - c.z;
              const double reach = q.radius + r;
              free = gx * gx + gy * gy + gz * gz >= reach * reach;
            }
          }
        }
      }
      if (!free) continue;
      long cy = iy;
      if (periodic_y) cy = ((cy % ny) + ny) % ny;
      grid.emplace(key(ix, cy, iz), placed.size());
      placed.push_back({c, r});
      done = true;
    }
    if (!done) ++failed;
  }
  if (failed > 0) {
    throw std::runtime_error(fmt::format("{} of {} particles found no free place in the insertion region after {} tries each; "
                                         "enlarge the region or insert fewer particles",
                                         failed, radii.size(), attempts));
  }
  return placed;
}

namespace {

// A whitespace-separated line as finite numbers; false when a field is not one.
bool numbers_of(const std::string& line, std::vector<double>& out) {
  out.clear();
  const char* at = line.c_str();
  while (true) {
    while (*at == ' ' || *at == '\t' || *at == '\r') ++at;
    if (*at == '\0') return true;
    char* end = nullptr;
    const double value = std::strtod(at, &end);
    if (end == at || !std::isfinite(value) || (*end != '\0' && *end != ' ' && *end != '\t' && *end != '\r')) return false;
    out.push_back(value);
    at = end;
  }
}

std::string trimmed(const std::string& line) {
  const auto first = line.find_first_not_of(" \t\r");
  if (first == std::string::npos) return {};
  return line.substr(first, line.find_last_not_of(" \t\r") - first + 1);
}

}  // namespace

DumpState parse_liggghts_dump(const std::string& text, const std::string& file, long long timestep) {
  std::istringstream in(text);
  std::string line;
  int number = 0;
  auto fail = [&](const std::string& why) -> void { throw std::runtime_error(fmt::format("{}:{}: {}", file, number, why)); };
  auto next = [&]() {
    if (!std::getline(in, line)) return false;
    ++number;
    return true;
  };
  DumpState chosen;
  long long chosen_step = -1;
  bool found = false, any = false;
  long long step = -1;
  long long expected_atoms = -1;
  std::vector<double> values;
  bool have_line = next();
  while (have_line) {
    const std::string item = trimmed(line);
    if (item.empty()) {
      have_line = next();
      continue;
    }
    // Whole numbers within what a long long holds (a larger value cannot be cast).
    const auto whole = [&] { return values.size() == 1 && values[0] == std::floor(values[0]) && std::abs(values[0]) < 9e18; };
    if (item == "ITEM: TIMESTEP") {
      if (!next() || !numbers_of(line, values) || !whole()) fail("expected the timestep (one whole number)");
      step = static_cast<long long>(values[0]);
      expected_atoms = -1;
    } else if (item == "ITEM: NUMBER OF ATOMS") {
      if (!next() || !numbers_of(line, values) || !whole() || values[0] < 0) {
        fail("expected the number of atoms (one whole number)");
      }
      expected_atoms = static_cast<long long>(values[0]);
    } else if (item.rfind("ITEM: BOX BOUNDS", 0) == 0) {
      for (int k = 0; k < 3; ++k) {
        if (!next() || !numbers_of(line, values) || values.size() < 2) fail("expected a box bound (low high) for each of x, y and z");
      }
    } else if (item.rfind("ITEM: ATOMS", 0) == 0) {
      if (expected_atoms < 0) fail("ITEM: ATOMS without ITEM: NUMBER OF ATOMS before it in its frame");
      // Columns by name, as LIGGGHTS writes them in the header.
      std::vector<std::string> columns;
      std::istringstream header(item.substr(11));
      for (std::string name; header >> name;) columns.push_back(name);
      auto column = [&](const char* name) {
        const auto it = std::find(columns.begin(), columns.end(), name);
        return it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
      };
      const int cx = column("x"), cy = column("y"), cz = column("z"), cr = column("radius");
      const int cvx = column("vx"), cvy = column("vy"), cvz = column("vz");
      if (cx < 0 || cy < 0 || cz < 0 || cr < 0) fail("the ATOMS header names no x, y, z or radius column (dump custom ... radius x y z vx vy vz)");
      const std::string names = fmt::format("{}", fmt::join(columns, " "));
      DumpState frame;
      for (long long k = 0; k < expected_atoms; ++k) {
        if (!next() || trimmed(line).rfind("ITEM:", 0) == 0) {
          fail(fmt::format("the frame of timestep {} ends after {} atoms, but ITEM: NUMBER OF ATOMS says {}", step, k, expected_atoms));
        }
        if (!numbers_of(line, values)) fail(fmt::format("'{}' is not a row of finite numbers ({})", trimmed(line), names));
        if (values.size() != columns.size()) fail(fmt::format("{} values, but the ATOMS header has {} columns ({})", values.size(), columns.size(), names));
        if (!(values[static_cast<std::size_t>(cr)] > 0.0)) fail(fmt::format("radius {} is not positive", values[static_cast<std::size_t>(cr)]));
        auto at = [&](int c) { return c < 0 ? 0.0 : values[static_cast<std::size_t>(c)]; };
        frame.placements.push_back({{at(cx), at(cy), at(cz)}, at(cr)});
        frame.velocities.push_back({at(cvx), at(cvy), at(cvz)});
      }
      have_line = next();
      if (have_line) {
        const std::string after = trimmed(line);
        if (!after.empty() && after.rfind("ITEM:", 0) != 0) {
          fail(fmt::format("more atoms than the {} that ITEM: NUMBER OF ATOMS says for timestep {}", expected_atoms, step));
        }
      }
      any = true;
      // The last frame, or the one asked for.
      if (timestep < 0 || step == timestep) {
        chosen = std::move(frame);
        chosen_step = step;
        found = true;
      }
      expected_atoms = -1;
      continue;
    } else if (item.rfind("ITEM:", 0) == 0) {
      // Another section (ITEM: BOX BOUNDS xy xz yz, user items): its lines up to the next ITEM.
      do {
        have_line = next();
      } while (have_line && trimmed(line).rfind("ITEM:", 0) != 0);
      continue;
    } else {
      fail(fmt::format("'{}' is not part of a LIGGGHTS dump (expected an ITEM: line)", item));
    }
    have_line = next();
  }
  if (!any) throw std::runtime_error(file + ": no ITEM: ATOMS frame: not a LIGGGHTS dump, or empty");
  if (!found) throw std::runtime_error(fmt::format("{}: no frame of timestep {}", file, timestep));
  if (chosen.placements.empty()) throw std::runtime_error(fmt::format("{}: the frame of timestep {} has no atoms", file, chosen_step));
  chosen.timestep = chosen_step;
  return chosen;
}

DumpState read_liggghts_dump(const std::string& path, long long timestep) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::stringstream text;
  text << in.rdbuf();
  return parse_liggghts_dump(text.str(), path, timestep);
}

}  // namespace ptdoe::dem
