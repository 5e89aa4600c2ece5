#include "ptdoe/sim/h5.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace ptdoe::h5 {
namespace {

// Sizes a damaged file may claim, refused before anything is allocated for them.
constexpr ssize_t kLongestName = 1 << 16;
constexpr std::size_t kLongestAttribute = 1 << 20;

// A dataset cannot hold more than its stored bytes inflate to: deflate expands at most about
// 1032-fold, so a claim beyond that (or beyond what its space allows) is a damaged file.
void check_plausible_size(hid_t set, double logical_bytes, const std::string& name) {
  const double stored = static_cast<double>(H5Dget_storage_size(set));
  if (!(logical_bytes <= 1100.0 * stored + 1048576.0)) {
    throw Error(fmt::format("dataset '{}' claims {:.3g} bytes but stores {:.3g} (damaged file?)", name, logical_bytes, stored));
  }
}

}  // namespace

void check(herr_t status, const std::string& what) {
  if (status < 0) throw Error("HDF5 failed to " + what);
}

Handle checked(hid_t id, herr_t (*close)(hid_t), const std::string& what) {
  if (id < 0) throw Error("HDF5 failed to " + what);
  return Handle(id, close);
}

void silence_hdf5() {
  static const bool silenced = [] {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    return true;
  }();
  (void)silenced;
}

Handle create_group(hid_t parent, const std::string& name) {
  // Links and attributes stay in the group's object header, which carries a checksum in the 1.8
  // format, rather than moving to "dense" heaps past 8 of them: HDF5 1.10.8 double-frees while it
  // rejects a damaged link heap (found by changing bytes of a store one at a time).
  Handle properties = checked(H5Pcreate(H5P_GROUP_CREATE), H5Pclose, "create group properties");
  check(H5Pset_link_phase_change(properties.get(), 65535, 65535), "keep links compact");
  check(H5Pset_attr_phase_change(properties.get(), 65535, 65535), "keep attributes compact");
  return checked(H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, properties.get(), H5P_DEFAULT), H5Gclose,
                 "create group " + name);
}

Handle open_group(hid_t parent, const std::string& name) {
  return checked(H5Gopen2(parent, name.c_str(), H5P_DEFAULT), H5Gclose, "open group " + name);
}

bool has_link(hid_t parent, const std::string& name) { return H5Lexists(parent, name.c_str(), H5P_DEFAULT) > 0; }

void write_scalar(hid_t object, const std::string& name, hid_t type, const void* value) {
  Handle space = checked(H5Screate(H5S_SCALAR), H5Sclose, "create dataspace");
  if (H5Aexists(object, name.c_str()) > 0) check(H5Adelete(object, name.c_str()), "replace attribute " + name);
  Handle attribute = checked(H5Acreate2(object, name.c_str(), type, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                             H5Aclose, "create attribute " + name);
  check(H5Awrite(attribute.get(), type, value), "write attribute " + name);
}

void write_double(hid_t object, const std::string& name, double value) {
  write_scalar(object, name, H5T_NATIVE_DOUBLE, &value);
}
void write_int(hid_t object, const std::string& name, long long value) {
  write_scalar(object, name, H5T_NATIVE_LLONG, &value);
}
void write_uint64(hid_t object, const std::string& name, std::uint64_t value) {
  write_scalar(object, name, H5T_NATIVE_UINT64, &value);
}
void write_string(hid_t object, const std::string& name, const std::string& value) {
  Handle type = checked(H5Tcopy(H5T_C_S1), H5Tclose, "copy string type");
  check(H5Tset_size(type.get(), std::max<std::size_t>(1, value.size())), "size string type");
  check(H5Tset_cset(type.get(), H5T_CSET_UTF8), "set string encoding");
  std::string padded = value.empty() ? std::string(1, '\0') : value;
  write_scalar(object, name, type.get(), padded.data());
}

void write_text(hid_t object, const std::string& name, const std::string& value) {
  // An object header holds at most 64 KiB of attributes; longer text becomes a dataset.
  constexpr std::size_t kLongestAttribute = 16 * 1024;
  if (H5Aexists(object, name.c_str()) > 0) check(H5Adelete(object, name.c_str()), "replace attribute " + name);
  if (has_link(object, name)) check(H5Ldelete(object, name.c_str(), H5P_DEFAULT), "replace dataset " + name);
  if (value.size() <= kLongestAttribute) {
    write_string(object, name, value);
    return;
  }
  Handle type = checked(H5Tcopy(H5T_C_S1), H5Tclose, "copy string type");
  check(H5Tset_size(type.get(), value.size()), "size string type");
  check(H5Tset_cset(type.get(), H5T_CSET_UTF8), "set string encoding");
  Handle space = checked(H5Screate(H5S_SCALAR), H5Sclose, "create dataspace");
  Handle set = checked(H5Dcreate2(object, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose,
                       "create dataset " + name);
  check(H5Dwrite(set.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, value.data()), "write dataset " + name);
}

std::string read_text(hid_t object, const std::string& name) {
  if (!has_link(object, name)) return read_string(object, name);
  Handle set = checked(H5Dopen2(object, name.c_str(), H5P_DEFAULT), H5Dclose, "open dataset " + name);
  Handle type = checked(H5Dget_type(set.get()), H5Tclose, "read dataset type");
  if (H5Tget_class(type.get()) != H5T_STRING || H5Tis_variable_str(type.get()) > 0) throw Error("dataset '" + name + "' is not text");
  const std::size_t size = H5Tget_size(type.get());
  check_plausible_size(set.get(), static_cast<double>(size), name);
  std::string value(size, '\0');
  check(H5Dread(set.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, value.data()), "read dataset " + name);
  const auto end = value.find('\0');
  if (end != std::string::npos) value.resize(end);
  return value;
}

// Fixed-length strings, null-padded to the longest: variable-length ones keep their text in a
// global heap whose references a damaged file can point anywhere (the library then crashes on
// reading), where a fixed-length array is bounded by its declared size, which is checked first.
// Over 16 KiB (an object header holds at most 64 KiB of attributes) the array becomes a dataset.
namespace {
constexpr std::size_t kLongestArrayAttribute = 16 * 1024;

Handle string_type(std::size_t size) {
  Handle type = checked(H5Tcopy(H5T_C_S1), H5Tclose, "copy string type");
  check(H5Tset_size(type.get(), size), "size string type");
  check(H5Tset_strpad(type.get(), H5T_STR_NULLPAD), "pad string type");
  check(H5Tset_cset(type.get(), H5T_CSET_UTF8), "set string encoding");
  return type;
}

std::vector<std::string> split_padded(const std::string& buffer, std::size_t count, std::size_t size) {
  std::vector<std::string> values;
  for (std::size_t i = 0; i < count; ++i) {
    std::string value = buffer.substr(i * size, size);
    const auto end = value.find('\0');
    if (end != std::string::npos) value.resize(end);
    values.push_back(std::move(value));
  }
  return values;
}
}  // namespace

void write_string_array(hid_t object, const std::string& name, const std::vector<std::string>& values) {
  if (H5Aexists(object, name.c_str()) > 0) check(H5Adelete(object, name.c_str()), "replace attribute " + name);
  if (has_link(object, name)) check(H5Ldelete(object, name.c_str(), H5P_DEFAULT), "replace dataset " + name);
  std::size_t longest = 1;
  for (const auto& v : values) longest = std::max(longest, v.size());
  const Handle type = string_type(longest);
  const hsize_t count = values.size();
  Handle space = checked(H5Screate_simple(1, &count, nullptr), H5Sclose, "create dataspace");
  std::string buffer(values.size() * longest, '\0');
  for (std::size_t i = 0; i < values.size(); ++i) buffer.replace(i * longest, values[i].size(), values[i]);
  if (buffer.size() > kLongestArrayAttribute) {
    Handle set = checked(H5Dcreate2(object, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose,
                         "create dataset " + name);
    if (!values.empty()) check(H5Dwrite(set.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer.data()), "write dataset " + name);
    return;
  }
  Handle attribute = checked(H5Acreate2(object, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
                             "create attribute " + name);
  if (!values.empty()) check(H5Awrite(attribute.get(), type.get(), buffer.data()), "write attribute " + name);
}

std::vector<std::string> read_string_array(hid_t object, const std::string& name) {
  const bool dataset = has_link(object, name);
  Handle handle = dataset ? checked(H5Dopen2(object, name.c_str(), H5P_DEFAULT), H5Dclose, "open dataset " + name) : open_attribute(object, name);
  Handle type = checked(dataset ? H5Dget_type(handle.get()) : H5Aget_type(handle.get()), H5Tclose, "read type of " + name);
  Handle space = checked(dataset ? H5Dget_space(handle.get()) : H5Aget_space(handle.get()), H5Sclose, "read dataspace of " + name);
  if (H5Tget_class(type.get()) != H5T_STRING || H5Tis_variable_str(type.get()) != 0 || H5Sget_simple_extent_ndims(space.get()) != 1) {
    throw Error("'" + name + "' is not an array of fixed-length strings");
  }
  hsize_t count = 0;
  H5Sget_simple_extent_dims(space.get(), &count, nullptr);
  const std::size_t size = H5Tget_size(type.get());
  const double bytes = static_cast<double>(count) * static_cast<double>(size);
  if (size == 0 || size > kLongestAttribute || count > 1000000 || bytes > 64.0 * kLongestAttribute) {
    throw Error("'" + name + "' has an implausible size (damaged file?)");
  }
  if (dataset) check_plausible_size(handle.get(), bytes, name);
  std::string buffer(static_cast<std::size_t>(count) * size, '\0');
  if (count > 0) {
    check(dataset ? H5Dread(handle.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer.data()) : H5Aread(handle.get(), type.get(), buffer.data()),
          "read " + name);
  }
  return split_padded(buffer, static_cast<std::size_t>(count), size);
}

std::vector<std::string> attribute_names(hid_t object) {
  std::vector<std::string> names;
  H5O_info_t info;
  check(H5Oget_info2(object, &info, H5O_INFO_NUM_ATTRS), "inspect object");
  for (hsize_t i = 0; i < info.num_attrs; ++i) {
    const ssize_t length = H5Aget_name_by_idx(object, ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
    if (length < 0 || length > kLongestName) throw Error("cannot read an attribute's name (damaged file?)");
    std::string name(static_cast<std::size_t>(length), '\0');
    H5Aget_name_by_idx(object, ".", H5_INDEX_NAME, H5_ITER_INC, i, name.data(), name.size() + 1, H5P_DEFAULT);
    names.push_back(name);
  }
  return names;
}

Handle open_attribute(hid_t object, const std::string& name) {
  if (H5Aexists(object, name.c_str()) <= 0) throw Error("missing attribute '" + name + "'");
  return checked(H5Aopen(object, name.c_str(), H5P_DEFAULT), H5Aclose, "open attribute " + name);
}

double read_double(hid_t object, const std::string& name) {
  Handle attribute = open_attribute(object, name);
  double value = 0.0;
  check(H5Aread(attribute.get(), H5T_NATIVE_DOUBLE, &value), "read attribute " + name);
  return value;
}
long long read_int(hid_t object, const std::string& name) {
  Handle attribute = open_attribute(object, name);
  long long value = 0;
  check(H5Aread(attribute.get(), H5T_NATIVE_LLONG, &value), "read attribute " + name);
  return value;
}
std::uint64_t read_uint64(hid_t object, const std::string& name) {
  Handle attribute = open_attribute(object, name);
  std::uint64_t value = 0;
  check(H5Aread(attribute.get(), H5T_NATIVE_UINT64, &value), "read attribute " + name);
  return value;
}
std::string read_string(hid_t object, const std::string& name) {
  Handle attribute = open_attribute(object, name);
  Handle type = checked(H5Aget_type(attribute.get()), H5Tclose, "read attribute type");
  if (H5Tget_class(type.get()) != H5T_STRING || H5Tis_variable_str(type.get()) > 0) throw Error("attribute '" + name + "' is not text");
  const std::size_t size = H5Tget_size(type.get());
  if (size == 0 || size > kLongestAttribute) throw Error("attribute '" + name + "' has an implausible size (damaged file?)");
  std::string value(size, '\0');
  check(H5Aread(attribute.get(), type.get(), value.data()), "read attribute " + name);
  const auto end = value.find('\0');
  if (end != std::string::npos) value.resize(end);
  return value;
}

void write_matrix(hid_t parent, const std::string& name, hid_t type, const void* data, std::size_t rows,
                  std::size_t cols) {
  const hsize_t dims[2] = {rows, cols};
  Handle space = checked(H5Screate_simple(2, dims, nullptr), H5Sclose, "create dataspace");
  Handle set = checked(H5Dcreate2(parent, name.c_str(), type, space.get(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                       H5Dclose, "create dataset " + name);
  if (rows * cols > 0) check(H5Dwrite(set.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "write dataset " + name);
}


namespace {

std::vector<hsize_t> dataset_dims(hid_t set) {
  Handle space = checked(H5Dget_space(set), H5Sclose, "read dataspace");
  const int rank = H5Sget_simple_extent_ndims(space.get());
  std::vector<hsize_t> dims(static_cast<std::size_t>(std::max(rank, 0)));
  H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  return dims;
}

template <typename T>
std::vector<T> read_all(hid_t parent, const std::string& name, hid_t type) {
  Handle set = checked(H5Dopen2(parent, name.c_str(), H5P_DEFAULT), H5Dclose, "open dataset " + name);
  double values = 1.0;
  for (auto d : dataset_dims(set.get())) values *= static_cast<double>(d);
  check_plausible_size(set.get(), values * static_cast<double>(sizeof(T)), name);
  const auto count = static_cast<std::size_t>(values);
  std::vector<T> out(count);
  if (count > 0) check(H5Dread(set.get(), type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()), "read dataset " + name);
  return out;
}

}  // namespace

std::vector<double> read_doubles(hid_t parent, const std::string& name) { return read_all<double>(parent, name, H5T_NATIVE_DOUBLE); }
std::vector<long long> read_integers(hid_t parent, const std::string& name) { return read_all<long long>(parent, name, H5T_NATIVE_LLONG); }

std::vector<std::string> link_names(hid_t group) {
  H5G_info_t info;
  check(H5Gget_info(group, &info), "list group");
  std::vector<std::string> out;
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    const ssize_t length = H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
    if (length < 0 || length > kLongestName) throw Error("cannot read a group member's name (damaged file?)");
    std::string name(static_cast<std::size_t>(length), '\0');
    H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, i, name.data(), name.size() + 1, H5P_DEFAULT);
    out.push_back(name);
  }
  return out;
}

}  // namespace ptdoe::h5
