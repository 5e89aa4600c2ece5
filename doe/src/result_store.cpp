#include "ptdoe/doe/result_store.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <ctime>
#include <functional>
#include <sstream>

#include <fmt/format.h>
#include <hdf5.h>

#include "ptdoe/sim/h5.hpp"

#include "ptdoe/version.hpp"

namespace ptdoe::doe {
namespace fs = std::filesystem;

using namespace h5;

namespace {

constexpr const char* kFormat = "ptdoe-results";
// 2: the factors' and responses' names and units as string arrays (1: newline-joined text, still read).
constexpr long kFormatVersion = 2;

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> out;
  if (text.empty()) return out;
  std::stringstream in(text);
  std::string line;
  while (std::getline(in, line)) out.push_back(line);
  return out;
}

void write_artifact(hid_t parent, const sim::Artifact& artifact) {
  std::vector<hsize_t> dims(artifact.shape.begin(), artifact.shape.end());
  if (dims.empty()) dims.push_back(artifact.values.size());
  Handle space = checked(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose,
                         "create dataspace");
  Handle properties = checked(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, "create properties");
  std::size_t count = 1;
  for (auto d : dims) count *= d;
  if (count > 0) {
    // Chunks of whole rows, about 1 MiB of doubles at most, deflated.
    std::vector<hsize_t> chunk = dims;
    hsize_t per_row = 1;
    for (std::size_t j = 1; j < dims.size(); ++j) per_row *= dims[j];
    chunk[0] = std::max<hsize_t>(1, std::min<hsize_t>(dims[0], (hsize_t{1} << 17) / std::max<hsize_t>(1, per_row)));
    check(H5Pset_chunk(properties.get(), static_cast<int>(chunk.size()), chunk.data()), "set chunking");
    check(H5Pset_deflate(properties.get(), 4), "set compression");
    check(H5Pset_fletcher32(properties.get()), "set checksums");  // a damaged chunk is an error, not wrong numbers
  }
  Handle set = checked(H5Dcreate2(parent, artifact.name.c_str(), H5T_NATIVE_DOUBLE, space.get(), H5P_DEFAULT,
                                  properties.get(), H5P_DEFAULT),
                       H5Dclose, "create dataset " + artifact.name);
  if (count > 0) {
    check(H5Dwrite(set.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, artifact.values.data()),
          "write dataset " + artifact.name);
  }
  write_string(set.get(), "unit", artifact.unit);
  if (artifact.grid_step > 0.0) write_double(set.get(), "grid_step", artifact.grid_step);
  if (!artifact.column_names.empty()) write_string_array(set.get(), "column_names", artifact.column_names);
  if (!artifact.column_units.empty()) write_string_array(set.get(), "column_units", artifact.column_units);
}

void write_record_as(hid_t parent, const std::string& name, const TrialRecord& record,
                     const std::function<void(hid_t)>& extra = {}) {
  if (has_link(parent, name)) check(H5Ldelete(parent, name.c_str(), H5P_DEFAULT), "replace " + name);
  Handle group = create_group(parent, name);
  if (extra) extra(group.get());
  write_int(group.get(), "trial", record.trial);
  write_int(group.get(), "row", record.row);
  write_int(group.get(), "replicate", record.replicate);
  write_uint64(group.get(), "seed", record.seed);
  write_text(group.get(), "message", record.message);
  write_double(group.get(), "wall_time_s", record.wall_time_s);
  write_string(group.get(), "finished_at", record.finished_at);
  {
    Handle g = create_group(group.get(), "factors");
    for (const auto& [k, v] : record.factors) write_double(g.get(), k, v);
  }
  {
    Handle g = create_group(group.get(), "levels");
    for (const auto& [k, v] : record.levels) write_int(g.get(), k, v);
  }
  {
    Handle g = create_group(group.get(), "responses");
    for (const auto& [k, v] : record.responses) write_double(g.get(), k, v);
  }
  {
    Handle g = create_group(group.get(), "diagnostics");
    for (const auto& [k, v] : record.diagnostics) write_double(g.get(), k, v);
  }
  {
    Handle g = create_group(group.get(), "notes");
    for (const auto& [k, v] : record.notes) write_string(g.get(), k, v);
  }
  if (!record.stand_ins.empty()) {
    write_string_array(group.get(), "stand_ins", std::vector<std::string>(record.stand_ins.begin(), record.stand_ins.end()));
  }
  if (!record.artifacts.empty()) {
    Handle g = create_group(group.get(), "artifacts");
    for (const auto& artifact : record.artifacts) write_artifact(g.get(), artifact);
  }
  // The status goes last: a group without it is not a finished trial.
  write_string(group.get(), "status", record.status);
}

void write_record(hid_t trials, const TrialRecord& record, int trial_count) {
  write_record_as(trials, trial_group_name(record.trial, trial_count), record);
}

// Reads a group written by write_record_as; false when it never finished.
bool read_record(hid_t g, TrialRecord& r) {
  if (H5Aexists(g, "status") <= 0) return false;
  r.trial = static_cast<int>(read_int(g, "trial"));
  r.row = static_cast<int>(read_int(g, "row"));
  r.replicate = static_cast<int>(read_int(g, "replicate"));
  r.seed = read_uint64(g, "seed");
  r.status = read_string(g, "status");
  r.message = read_text(g, "message");
  r.wall_time_s = read_double(g, "wall_time_s");
  r.finished_at = read_string(g, "finished_at");
  auto read_doubles = [&](const char* sub, std::map<std::string, double>& into) {
    if (!has_link(g, sub)) return;
    Handle s = open_group(g, sub);
    for (const auto& key : attribute_names(s.get())) into[key] = read_double(s.get(), key);
  };
  read_doubles("factors", r.factors);
  read_doubles("responses", r.responses);
  read_doubles("diagnostics", r.diagnostics);
  if (has_link(g, "levels")) {
    Handle s = open_group(g, "levels");
    for (const auto& key : attribute_names(s.get())) r.levels[key] = static_cast<int>(read_int(s.get(), key));
  }
  if (has_link(g, "notes")) {
    Handle s = open_group(g, "notes");
    for (const auto& key : attribute_names(s.get())) r.notes[key] = read_string(s.get(), key);
  }
  // (files written before 2026-12-24 have none)
  if (H5Aexists(g, "stand_ins") > 0) {
    for (auto& name : read_string_array(g, "stand_ins")) r.stand_ins.insert(std::move(name));
  }
  return true;
}


void sync_path(const fs::path& path, bool directory) {
  const int fd = ::open(path.c_str(), directory ? O_RDONLY | O_DIRECTORY : O_RDONLY);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

fs::path temporary_of(const fs::path& file) { return fs::path(file.string() + ".tmp"); }

// Files are written in HDF5's 1.8 format (readable by HDF5 1.8 and later), whose superblock,
// object headers, groups and attribute heaps carry checksums: a damaged file is refused when
// read instead of its garbage being parsed (HDF5 1.10.8 reads a damaged 1.6-format object header
// out of bounds, a finding of the store fuzzer).
Handle checksummed_access() {
  Handle access = checked(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, "create file access properties");
  check(H5Pset_libver_bounds(access.get(), H5F_LIBVER_V18, H5F_LIBVER_V18), "choose the file format");
  return access;
}

// Applies `change` to a copy of `file` (or a new file) and renames the copy over it.
void atomic_update(const fs::path& file, bool exists, const std::function<void(hid_t)>& change) {
  silence_hdf5();
  const fs::path temporary = temporary_of(file);
  std::error_code ignored;
  fs::remove(temporary, ignored);
  {
    Handle handle;
    const Handle access = checksummed_access();
    if (exists) {
      fs::copy_file(file, temporary, fs::copy_options::overwrite_existing);
      handle = checked(H5Fopen(temporary.c_str(), H5F_ACC_RDWR, access.get()), H5Fclose, "reopen " + file.string());
    } else {
      handle = checked(H5Fcreate(temporary.c_str(), H5F_ACC_EXCL, H5P_DEFAULT, access.get()), H5Fclose,
                       "create " + temporary.string());
    }
    try {
      change(handle.get());
      check(H5Fflush(handle.get(), H5F_SCOPE_GLOBAL), "flush " + temporary.string());
    } catch (...) {
      // The store as it was stays; the half-made copy goes.
      handle = Handle();
      fs::remove(temporary, ignored);
      throw;
    }
  }
  sync_path(temporary, false);
  fs::rename(temporary, file);
  sync_path(file.parent_path().empty() ? fs::path(".") : file.parent_path(), true);
}

}  // namespace

std::string utc_timestamp() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return buffer;
}

std::string trial_group_name(int trial, int trial_count) {
  const int width = std::max<int>(3, static_cast<int>(std::to_string(trial_count).size()));
  return fmt::format("{:0{}d}", trial, width);
}

ResultStore ResultStore::create(const fs::path& dir, const Plan& plan) {
  fs::create_directories(dir);
  const fs::path file = dir / kFileName;
  if (fs::exists(file)) {
    throw StoreError(fmt::format("{} already exists; pass --resume to finish that run, or choose another -o "
                                 "directory (nothing was overwritten)",
                                 file.string()));
  }
  std::vector<std::string> factor_names, factor_units, response_names, response_units, response_si_units;
  for (const auto& f : plan.factors) {
    factor_names.push_back(f.name);
    factor_units.push_back(f.unit);
  }
  for (const auto& r : plan.responses) {
    response_names.push_back(r.name);
    response_units.push_back(r.unit);
    response_si_units.push_back(sim::si_symbol(r.dimension));
  }
  const auto trials = plan.trials();
  atomic_update(file, false, [&](hid_t h5) {
    write_string(h5, "format", kFormat);
    write_int(h5, "format_version", kFormatVersion);
    Handle group = create_group(h5, "plan");
    const hid_t g = group.get();
    write_string(g, "name", plan.name);
    write_string(g, "simulator", plan.simulator);
    write_string(g, "array", plan.array->name);
    write_string(g, "hash", plan.hash);
    write_text(g, "resolved_yaml", plan.resolved_text);
    write_text(g, "source_yaml", plan.source_text);
    write_string(g, "program_version", kVersion);
    write_string(g, "created_at", utc_timestamp());
    write_int(g, "trial_count", plan.trial_count());
    write_int(g, "replicates", plan.replicates);
    write_uint64(g, "seed", plan.seed);
    write_string_array(g, "factor_names", factor_names);
    write_string_array(g, "factor_units", factor_units);
    write_string_array(g, "response_names", response_names);
    write_string_array(g, "response_units", response_units);
    write_string_array(g, "response_si_units", response_si_units);
    std::vector<int> levels;
    std::vector<double> values;
    for (const auto& t : trials) {
      for (int l : t.levels) levels.push_back(l + 1);
      values.insert(values.end(), t.values.begin(), t.values.end());
    }
    write_matrix(g, "design_levels", H5T_NATIVE_INT, levels.data(), trials.size(), plan.factors.size());
    write_matrix(g, "design_values", H5T_NATIVE_DOUBLE, values.data(), trials.size(), plan.factors.size());
    create_group(h5, "trials");
  });
  return open(dir);
}

ResultStore ResultStore::open(const fs::path& dir) {
  silence_hdf5();
  const fs::path file = fs::is_directory(dir) ? dir / kFileName : dir;
  if (!fs::exists(file)) throw StoreError(fmt::format("{} does not exist (no run was started there)", file.string()));
  if (H5Fis_hdf5(file.c_str()) <= 0) {
    throw StoreError(fmt::format("{} is not an HDF5 file (truncated, damaged or foreign)", file.string()));
  }
  Handle h5(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!h5.valid()) throw StoreError(fmt::format("{} cannot be opened as HDF5 (truncated or damaged)", file.string()));
  ResultStore store(file);
  try {
    if (read_string(h5.get(), "format") != kFormat) throw StoreError("wrong format tag");
    const long long version = read_int(h5.get(), "format_version");
    if (version > kFormatVersion) {
      throw StoreError(fmt::format("format version {} is newer than this program reads ({})", version,
                                   kFormatVersion));
    }
    Handle group = open_group(h5.get(), "plan");
    const hid_t g = group.get();
    StoredPlan& p = store.plan_;
    p.name = read_string(g, "name");
    p.simulator = read_string(g, "simulator");
    p.array = read_string(g, "array");
    p.hash = read_string(g, "hash");
    p.resolved_yaml = read_text(g, "resolved_yaml");
    p.source_yaml = read_text(g, "source_yaml");
    p.program_version = read_string(g, "program_version");
    p.created_at = read_string(g, "created_at");
    p.trial_count = static_cast<int>(read_int(g, "trial_count"));
    p.replicates = static_cast<int>(read_int(g, "replicates"));
    // Format 1 joined each list into one newline-separated string (a name list over 16 KiB as a dataset).
    const auto names = [&](const std::string& key) {
      return version >= 2 ? read_string_array(g, key) : split_lines(read_text(g, key));
    };
    p.factor_names = names("factor_names");
    p.factor_units = names("factor_units");
    p.response_names = names("response_names");
    p.response_units = names("response_units");
    p.response_si_units = names("response_si_units");
    if (version < 2) {
      // Joined text lost a trailing empty unit.
      p.factor_units.resize(p.factor_names.size());
      p.response_units.resize(p.response_names.size());
      p.response_si_units.resize(p.response_names.size());
    } else if (p.factor_units.size() != p.factor_names.size() || p.response_units.size() != p.response_names.size() ||
               p.response_si_units.size() != p.response_names.size()) {
      throw StoreError("the names and units of /plan do not pair up");
    }
    if (!has_link(h5.get(), "trials")) throw StoreError("no /trials group");
  } catch (const StoreError& error) {
    throw StoreError(fmt::format("{} is not a ptdoe results store ({})", file.string(), error.what()));
  }
  return store;
}

std::map<int, TrialRecord> ResultStore::read_trials() const {
  silence_hdf5();
  Handle h5 = checked(H5Fopen(path_.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "open " + path_.string());
  Handle trials = open_group(h5.get(), "trials");
  std::map<int, TrialRecord> out;
  for (const auto& name : link_names(trials.get())) {
    Handle group = open_group(trials.get(), name);
    TrialRecord r;
    if (!read_record(group.get(), r)) continue;
    // A damaged or edited file may hold a trial the plan does not have.
    if (r.trial < 1 || r.trial > plan_.trial_count) {
      throw StoreError(fmt::format("/trials/{} holds trial {}, but the plan has trials 1 to {} (damaged file?)", name, r.trial,
                                   plan_.trial_count));
    }
    out[r.trial] = std::move(r);
  }
  return out;
}

std::optional<sim::Artifact> ResultStore::read_artifact(int trial, const std::string& name) const {
  silence_hdf5();
  Handle h5 = checked(H5Fopen(path_.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "open " + path_.string());
  Handle trials = open_group(h5.get(), "trials");
  const std::string group_name = trial_group_name(trial, plan_.trial_count);
  if (!has_link(trials.get(), group_name)) return std::nullopt;
  Handle group = open_group(trials.get(), group_name);
  if (!has_link(group.get(), "artifacts")) return std::nullopt;
  Handle artifacts = open_group(group.get(), "artifacts");
  if (!has_link(artifacts.get(), name)) return std::nullopt;
  Handle set = checked(H5Dopen2(artifacts.get(), name.c_str(), H5P_DEFAULT), H5Dclose, "open dataset " + name);
  Handle space = checked(H5Dget_space(set.get()), H5Sclose, "dataspace of " + name);
  const int rank = H5Sget_simple_extent_ndims(space.get());
  std::vector<hsize_t> dims(static_cast<std::size_t>(std::max(rank, 0)));
  H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  sim::Artifact out;
  out.name = name;
  out.shape.assign(dims.begin(), dims.end());
  out.values = read_doubles(artifacts.get(), name);
  out.unit = read_string(set.get(), "unit");
  if (H5Aexists(set.get(), "grid_step") > 0) out.grid_step = read_double(set.get(), "grid_step");
  if (H5Aexists(set.get(), "column_names") > 0) out.column_names = read_string_array(set.get(), "column_names");
  if (H5Aexists(set.get(), "column_units") > 0) out.column_units = read_string_array(set.get(), "column_units");
  return out;
}

std::vector<std::string> ResultStore::read_artifact_names(int trial) const {
  silence_hdf5();
  Handle h5 = checked(H5Fopen(path_.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "open " + path_.string());
  Handle trials = open_group(h5.get(), "trials");
  const std::string group_name = trial_group_name(trial, plan_.trial_count);
  if (!has_link(trials.get(), group_name)) return {};
  Handle group = open_group(trials.get(), group_name);
  if (!has_link(group.get(), "artifacts")) return {};
  Handle artifacts = open_group(group.get(), "artifacts");
  return link_names(artifacts.get());
}

std::vector<ConfirmationRecord> ResultStore::read_confirmations() const {
  silence_hdf5();
  Handle h5 = checked(H5Fopen(path_.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "open " + path_.string());
  std::vector<ConfirmationRecord> out;
  if (!has_link(h5.get(), "confirmations")) return out;
  Handle all = open_group(h5.get(), "confirmations");
  for (const auto& name : link_names(all.get())) {
    Handle group = open_group(all.get(), name);
    ConfirmationRecord c;
    if (!read_record(group.get(), c.run)) continue;
    c.label = read_string(group.get(), "label");
    Handle predicted = open_group(group.get(), "predicted");
    for (const auto& key : attribute_names(predicted.get())) c.predicted[key] = read_double(predicted.get(), key);
    out.push_back(std::move(c));
  }
  return out;
}

void ResultStore::replace_confirmations(const std::vector<ConfirmationRecord>& records) {
  atomic_update(path_, true, [&](hid_t h5) {
    if (has_link(h5, "confirmations")) check(H5Ldelete(h5, "confirmations", H5P_DEFAULT), "replace confirmations");
    Handle all = create_group(h5, "confirmations");
    for (std::size_t i = 0; i < records.size(); ++i) {
      const ConfirmationRecord& c = records[i];
      write_record_as(all.get(), fmt::format("{:02d}", i + 1), c.run, [&](hid_t g) {
        write_string(g, "label", c.label);
        Handle predicted = create_group(g, "predicted");
        for (const auto& [k, v] : c.predicted) write_double(predicted.get(), k, v);
      });
    }
  });
}

void ResultStore::commit(const std::vector<TrialRecord>& records) {
  if (records.empty()) return;
  const int count = plan_.trial_count;
  atomic_update(path_, true, [&](hid_t h5) {
    Handle trials = open_group(h5, "trials");
    for (const auto& record : records) write_record(trials.get(), record, count);
  });
}

// The readers with the file's name on any failure (a damaged file fails deep in HDF5).
template <typename F>
auto ResultStore::naming_file(F&& read) const {
  try {
    return read();
  } catch (const StoreError& error) {
    const std::string what = error.what();
    if (what.rfind(path_.string(), 0) == 0) throw;
    throw StoreError(path_.string() + ": " + what);
  }
}

std::map<int, TrialRecord> ResultStore::trials() const {
  return naming_file([&] { return read_trials(); });
}

std::optional<sim::Artifact> ResultStore::artifact(int trial, const std::string& name) const {
  return naming_file([&] { return read_artifact(trial, name); });
}

std::vector<std::string> ResultStore::artifact_names(int trial) const {
  return naming_file([&] { return read_artifact_names(trial); });
}

std::vector<ConfirmationRecord> ResultStore::confirmations() const {
  return naming_file([&] { return read_confirmations(); });
}

}  // namespace ptdoe::doe
