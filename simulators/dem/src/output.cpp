// Snapshots and restarts of the DEM engine in HDF5, and the XDMF index that lets ParaView open a
// series of snapshots as particles with radius, velocity and force.

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <fstream>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>

#include "ptdoe/dem/engine.hpp"
#include "ptdoe/dem/output.hpp"
#include "ptdoe/sim/h5.hpp"

namespace ptdoe::dem {

using namespace h5;
namespace fs = std::filesystem;

namespace {

Handle create_file(const fs::path& file) {
  silence_hdf5();
  return checked(H5Fcreate(file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose, "create " + file.string());
}

Handle open_file(const fs::path& file) {
  silence_hdf5();
  return checked(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "open " + file.string());
}

void write_vector(hid_t parent, const std::string& name, const std::vector<double>& v) {
  write_matrix(parent, name, H5T_NATIVE_DOUBLE, v.data(), v.size(), 1);
}

std::vector<double> interleave(const std::vector<double>& a, const std::vector<double>& b, const std::vector<double>& c) {
  std::vector<double> out;
  out.reserve(3 * a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    out.push_back(a[i]);
    out.push_back(b[i]);
    out.push_back(c[i]);
  }
  return out;
}

// One kind of contact history (the pairs', or one wall's) in `group`: a dataset per slot, named by
// slot (format 2) or by field (format 1, read only), and one of the contact flag.
template <class State, class Slots>
void write_slots(hid_t group, const std::vector<State>& states, const Slots& slots) {
  for (const auto& slot : slots) {
    std::vector<double> values;
    values.reserve(states.size());
    for (const State& s : states) values.push_back(s.*slot.field);
    write_vector(group, slot.name, values);
  }
}
// A contact flag of each state, one dataset.
template <class Flag>
void write_flags(hid_t group, const Flag& flag_slot, const std::vector<long long>& flags) {
  write_matrix(group, flag_slot.name, H5T_NATIVE_LLONG, flags.data(), flags.size(), 1);
}
template <class State, class Slots, class Flag>
void write_history(hid_t group, const std::vector<State>& states, const Slots& slots, const Flag& flag_slot, bool State::*flag) {
  write_slots(group, states, slots);
  std::vector<long long> flags;
  flags.reserve(states.size());
  for (const State& s : states) flags.push_back(s.*flag);
  write_flags(group, flag_slot, flags);
}

// Format 1 named the histories' datasets by field, later formats by slot.
bool names_by_slot(long long version) { return version >= 2; }

// A history dataset must hold one value per contact (an error naming the file, the dataset and `what`).
void check_history_size(std::size_t values, std::size_t states, const char* name, const fs::path& file, const std::string& what) {
  if (values != states) throw Error(fmt::format("{}: the contact history '{}' holds {} values for {} {}", file.string(), name, values, states, what));
}
template <class State, class Slots>
void read_slots(hid_t group, std::vector<State>& states, const Slots& slots, long long version, const fs::path& file, const std::string& what) {
  for (const auto& slot : slots) {
    if (slot.since_format > version) continue;  // an older file: the model did not exist, its history is zero
    const char* name = names_by_slot(version) ? slot.name : slot.first_format_name;
    const auto values = read_doubles(group, name);
    check_history_size(values.size(), states.size(), name, file, what);
    for (std::size_t k = 0; k < states.size(); ++k) states[k].*slot.field = values[k];
  }
}
// A contact flag's dataset in a file of format `version`, and its values (0 or 1).
template <class Flag>
const char* flag_name(const Flag& flag_slot, long long version) {
  return names_by_slot(version) ? flag_slot.name : flag_slot.first_format_name;
}
template <class Flag>
std::vector<long long> read_flags(hid_t group, const Flag& flag_slot, long long version) {
  return read_integers(group, flag_name(flag_slot, version));
}
// Reads a history back into `states` from a file of format `version`: sized by the flag's dataset
// when `sized_by_flag`, else every dataset must hold states.size() values.
template <class State, class Slots, class Flag>
void read_history(hid_t group, std::vector<State>& states, const Slots& slots, const Flag& flag_slot, bool State::*flag, long long version,
                  bool sized_by_flag, const fs::path& file, const std::string& what) {
  const auto flags = read_flags(group, flag_slot, version);
  if (sized_by_flag) states.assign(flags.size(), State{});
  check_history_size(flags.size(), states.size(), flag_name(flag_slot, version), file, what);
  for (std::size_t k = 0; k < states.size(); ++k) states[k].*flag = flags[k] != 0;
  read_slots(group, states, slots, version, file, what);
}

}  // namespace

void Engine::write_snapshot(const fs::path& file) const {
  Handle h = create_file(file);
  const std::size_t n = p_.size();
  write_double(h.get(), "time", time_);
  write_int(h.get(), "step", step_);
  write_matrix(h.get(), "position", H5T_NATIVE_DOUBLE, interleave(p_.x, p_.y, p_.z).data(), n, 3);
  write_matrix(h.get(), "velocity", H5T_NATIVE_DOUBLE, interleave(p_.vx, p_.vy, p_.vz).data(), n, 3);
  write_matrix(h.get(), "angular_velocity", H5T_NATIVE_DOUBLE, interleave(p_.wx, p_.wy, p_.wz).data(), n, 3);
  write_matrix(h.get(), "force", H5T_NATIVE_DOUBLE, interleave(p_.fx, p_.fy, p_.fz).data(), n, 3);
  write_vector(h.get(), "radius", p_.radius);
  std::vector<long long> ids(p_.id.begin(), p_.id.end());
  write_matrix(h.get(), "id", H5T_NATIVE_LLONG, ids.data(), n, 1);
}

// The slots a pair's and a wall contact's histories share (the same names from format 2 on; format
// 1 named the datasets by field, `first`: the springs' three, then the JKR radius's).
// (Slot: Engine::HistorySlot<State>, named by the members that call it.)
template <class Slot, class State>
constexpr std::array<Slot, 7> contact_history_slots(const char* const (&first)[4]) {
  return {{{"tangential.spring_x", first[0], &State::sx},
           {"tangential.spring_y", first[1], &State::sy},
           {"tangential.spring_z", first[2], &State::sz},
           {"jkr.contact_radius", first[3], &State::radius},
           {"rolling.spring_torque_x", nullptr, &State::mx, 3},
           {"rolling.spring_torque_y", nullptr, &State::my, 3},
           {"rolling.spring_torque_z", nullptr, &State::mz, 3}}};
}

std::span<const Engine::HistorySlot<Engine::PairHistory>> Engine::pair_history_slots() {
  static constexpr const char* first[] = {"pair_sx", "pair_sy", "pair_sz", "pair_radius"};
  static constexpr auto slots = contact_history_slots<HistorySlot<PairHistory>, PairHistory>(first);
  return slots;
}

std::span<const Engine::HistorySlot<Engine::WallState>> Engine::wall_history_slots() {
  static constexpr const char* first[] = {"sx", "sy", "sz", "radius"};
  static constexpr auto slots = contact_history_slots<HistorySlot<WallState>, WallState>(first);
  return slots;
}

void Engine::save_restart(const fs::path& file) const {
  Handle h = create_file(file);
  const hid_t f = h.get();
  write_string(f, "format", "ptdoe-dem-restart");
  write_int(f, "format_version", kRestartFormat);
  write_double(f, "time", time_);
  write_int(f, "step", step_);
  write_int(f, "builds", builds_);
  write_int(f, "forces_valid", forces_valid_ ? 1 : 0);
  write_int(f, "next_id", next_id_);
  write_int(f, "walls", static_cast<long long>(walls_.size()));
  write_double(f, "reference_energy", reference_energy_);
  const std::vector<std::pair<const char*, const std::vector<double>*>> arrays = {
      {"x", &p_.x}, {"y", &p_.y}, {"z", &p_.z}, {"vx", &p_.vx}, {"vy", &p_.vy}, {"vz", &p_.vz}, {"wx", &p_.wx}, {"wy", &p_.wy},
      {"wz", &p_.wz}, {"fx", &p_.fx}, {"fy", &p_.fy}, {"fz", &p_.fz}, {"tx", &p_.tx}, {"ty", &p_.ty}, {"tz", &p_.tz},
      {"radius", &p_.radius}, {"mass", &p_.mass}, {"inverse_mass", &p_.inverse_mass}, {"inverse_inertia", &p_.inverse_inertia},
      {"ux", &ux_}, {"uy", &uy_}, {"uz", &uz_}, {"ox", &ox_}, {"oy", &oy_}, {"oz", &oz_},
      {"built_x", &built_x_}, {"built_y", &built_y_}, {"built_z", &built_z_}};
  for (const auto& [name, v] : arrays) write_vector(f, name, *v);
  std::vector<long long> material(p_.material.begin(), p_.material.end()), id(p_.id.begin(), p_.id.end());
  write_matrix(f, "material", H5T_NATIVE_LLONG, material.data(), material.size(), 1);
  write_matrix(f, "id", H5T_NATIVE_LLONG, id.data(), id.size(), 1);
  std::vector<long long> frozen(p_.frozen.begin(), p_.frozen.end());
  write_matrix(f, "frozen", H5T_NATIVE_LLONG, frozen.data(), frozen.size(), 1);
  std::vector<long long> pi, pj;
  for (const auto& c : pairs_) {
    pi.push_back(c.i);
    pj.push_back(c.j);
  }
  write_matrix(f, "pair_i", H5T_NATIVE_LLONG, pi.data(), pi.size(), 1);
  write_matrix(f, "pair_j", H5T_NATIVE_LLONG, pj.data(), pj.size(), 1);
  // The contact histories by slot name (format 2), a dataset per slot's quantity.
  Handle pair_history = create_group(f, "pair_history");
  // Every slot is written whatever the models (zero where a model is not used), so that a file's
  // layout is its format's.
  write_slots(pair_history.get(), histories_, pair_history_slots());
  std::vector<long long> attached;
  attached.reserve(pairs_.size());
  for (const Contact& c : pairs_) attached.push_back(c.attached);
  write_flags(pair_history.get(), kPairAttached, attached);
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    Handle g = create_group(f, fmt::format("wall_{}", w));
    Handle history = create_group(g.get(), "history");
    write_history(history.get(), wall_states_[w], wall_history_slots(), kWallActive, &WallState::active);
    std::vector<long long> candidates;
    if (w < wall_candidates_.size()) candidates.assign(wall_candidates_[w].begin(), wall_candidates_[w].end());
    write_matrix(g.get(), "candidates", H5T_NATIVE_LLONG, candidates.data(), candidates.size(), 1);
    const Vec3 o = w < built_wall_offset_.size() ? built_wall_offset_[w] : Vec3{};
    write_double(g.get(), "built_offset_x", o.x);
    write_double(g.get(), "built_offset_y", o.y);
    write_double(g.get(), "built_offset_z", o.z);
    write_int(g.get(), "has_offset", w < built_wall_offset_.size());
  }
}

void Engine::load_restart(const fs::path& file) {
  Handle h = open_file(file);
  const hid_t f = h.get();
  if (read_string(f, "format") != "ptdoe-dem-restart") throw Error(file.string() + " is not a DEM restart file");
  // Format 1 (no version written) named the histories' datasets by field; format 2 by slot;
  // format 3 added epsd2's rolling spring.
  const long long version = H5Aexists(f, "format_version") > 0 ? read_int(f, "format_version") : 1;
  if (version < 1 || version > kRestartFormat) {
    throw Error(fmt::format("{} is a DEM restart file of format {}; this program reads formats 1 to {} (a newer ptdoe wrote it?)",
                            file.string(), version, kRestartFormat));
  }
  const bool by_slot = names_by_slot(version);
  if (read_int(f, "walls") != static_cast<long long>(walls_.size())) {
    throw Error(fmt::format("{} was written with {} walls; this engine has {}", file.string(), read_int(f, "walls"), walls_.size()));
  }
  time_ = read_double(f, "time");
  step_ = static_cast<long>(read_int(f, "step"));
  builds_ = static_cast<long>(read_int(f, "builds"));
  forces_valid_ = read_int(f, "forces_valid") != 0;
  next_id_ = read_int(f, "next_id");
  reference_energy_ = read_double(f, "reference_energy");
  const std::vector<std::pair<const char*, std::vector<double>*>> arrays = {
      {"x", &p_.x}, {"y", &p_.y}, {"z", &p_.z}, {"vx", &p_.vx}, {"vy", &p_.vy}, {"vz", &p_.vz}, {"wx", &p_.wx}, {"wy", &p_.wy},
      {"wz", &p_.wz}, {"fx", &p_.fx}, {"fy", &p_.fy}, {"fz", &p_.fz}, {"tx", &p_.tx}, {"ty", &p_.ty}, {"tz", &p_.tz},
      {"radius", &p_.radius}, {"mass", &p_.mass}, {"inverse_mass", &p_.inverse_mass}, {"inverse_inertia", &p_.inverse_inertia},
      {"ux", &ux_}, {"uy", &uy_}, {"uz", &uz_}, {"ox", &ox_}, {"oy", &oy_}, {"oz", &oz_},
      {"built_x", &built_x_}, {"built_y", &built_y_}, {"built_z", &built_z_}};
  for (const auto& [name, v] : arrays) *v = read_doubles(f, name);
  const auto material = read_integers(f, "material");
  const auto id = read_integers(f, "id");
  p_.material.assign(material.begin(), material.end());
  p_.id.assign(id.begin(), id.end());
  p_.frozen.assign(id.size(), 0);
  if (has_link(f, "frozen")) {
    const auto frozen = read_integers(f, "frozen");
    p_.frozen.assign(frozen.begin(), frozen.end());
  }
  const auto pi = read_integers(f, "pair_i"), pj = read_integers(f, "pair_j");
  pairs_.assign(pi.size(), Contact{});
  for (std::size_t k = 0; k < pi.size(); ++k) {
    pairs_[k].i = static_cast<std::uint32_t>(pi[k]);
    pairs_[k].j = static_cast<std::uint32_t>(pj[k]);
  }
  {
    std::optional<Handle> group;
    if (by_slot) group.emplace(open_group(f, "pair_history"));
    const hid_t where = by_slot ? group->get() : f;
    const auto attached = read_flags(where, kPairAttached, version);
    check_history_size(attached.size(), pairs_.size(), flag_name(kPairAttached, version), file, "pairs");
    histories_.assign(pairs_.size(), PairHistory{});
    read_slots(where, histories_, pair_history_slots(), version, file, "pairs");
    auto bits = [](double v) { return std::bit_cast<std::uint64_t>(v) << 1; };  // -0 counts as zero, as the pair loop does
    for (std::size_t k = 0; k < pairs_.size(); ++k) {
      PairHistory& h = histories_[k];
      if (!spring_rolling_any_) h.mx = h.my = h.mz = 0.0;  // an epsd2 run's springs, unused here
      pairs_[k].attached = attached[k] != 0;
      pairs_[k].tangential_loaded = (bits(h.sx) | bits(h.sy) | bits(h.sz)) != 0;
      pairs_[k].spring_loaded = h.mx != 0.0 || h.my != 0.0 || h.mz != 0.0;
    }
  }
  cache_tear_off(pairs_, histories_);
  pair_cut_.clear();
  wall_states_.assign(walls_.size(), {});
  wall_candidates_.assign(walls_.size(), {});
  built_wall_offset_.clear();
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    Handle g = open_group(f, fmt::format("wall_{}", w));
    std::optional<Handle> group;
    if (by_slot) group.emplace(open_group(g.get(), "history"));
    read_history(by_slot ? group->get() : g.get(), wall_states_[w], wall_history_slots(), kWallActive, &WallState::active, version, true,
                 file, fmt::format("particles of wall {}", w));
    for (long long c : read_integers(g.get(), "candidates")) wall_candidates_[w].push_back(static_cast<std::uint32_t>(c));
    if (read_int(g.get(), "has_offset") != 0) {
      built_wall_offset_.push_back({read_double(g.get(), "built_offset_x"), read_double(g.get(), "built_offset_y"),
                                    read_double(g.get(), "built_offset_z")});
    }
  }
}

namespace {

// Text inside an XML attribute or element, as written.
std::string xml_escaped(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace

SnapshotSeries::SnapshotSeries(fs::path folder, std::string name) : folder_(std::move(folder)), name_(std::move(name)) {
  // The name becomes file names beside the index: one plain component, no separators or controls.
  const bool plain = !name_.empty() && name_ != "." && name_ != ".." &&
                     std::none_of(name_.begin(), name_.end(), [](char c) { return c == '/' || static_cast<unsigned char>(c) < 0x20; });
  if (!plain) throw std::invalid_argument("snapshot series name '" + name_ + "' is not a plain file name");
  fs::create_directories(folder_);
}

fs::path SnapshotSeries::write(const Engine& engine) {
  const std::string file = fmt::format("{}_{:05d}.h5", name_, entries_.size());
  engine.write_snapshot(folder_ / file);
  entries_.push_back({file, engine.time(), engine.particles().size()});
  // The index is rewritten whole each time, so it always lists every snapshot written so far.
  std::ofstream xmf(folder_ / (name_ + ".xmf"));
  xmf << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n <Domain>\n"
         "  <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const auto& e : entries_) {
    auto item = [&](const char* path, int columns, const char* type, int precision) {
      const std::string dims = columns > 1 ? fmt::format("{} {}", e.particles, columns) : fmt::format("{}", e.particles);
      return fmt::format("<DataItem Dimensions=\"{}\" NumberType=\"{}\" Precision=\"{}\" Format=\"HDF\">{}:/{}</DataItem>", dims, type,
                         precision, xml_escaped(e.file), path);
    };
    xmf << fmt::format("   <Grid Name=\"{}\" GridType=\"Uniform\">\n    <Time Value=\"{:.17g}\"/>\n", xml_escaped(e.file), e.time);
    xmf << fmt::format("    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"{}\" NodesPerElement=\"1\"/>\n", e.particles);
    xmf << "    <Geometry GeometryType=\"XYZ\">" << item("position", 3, "Float", 8) << "</Geometry>\n";
    xmf << "    <Attribute Name=\"radius\" AttributeType=\"Scalar\" Center=\"Node\">" << item("radius", 1, "Float", 8) << "</Attribute>\n";
    xmf << "    <Attribute Name=\"velocity\" AttributeType=\"Vector\" Center=\"Node\">" << item("velocity", 3, "Float", 8) << "</Attribute>\n";
    xmf << "    <Attribute Name=\"angular_velocity\" AttributeType=\"Vector\" Center=\"Node\">" << item("angular_velocity", 3, "Float", 8)
        << "</Attribute>\n";
    xmf << "    <Attribute Name=\"force\" AttributeType=\"Vector\" Center=\"Node\">" << item("force", 3, "Float", 8) << "</Attribute>\n";
    xmf << "    <Attribute Name=\"id\" AttributeType=\"Scalar\" Center=\"Node\">" << item("id", 1, "Int", 8) << "</Attribute>\n";
    xmf << "   </Grid>\n";
  }
  xmf << "  </Grid>\n </Domain>\n</Xdmf>\n";
  return folder_ / file;
}

}  // namespace ptdoe::dem
