#pragma once
// Thin RAII helpers over the HDF5 C API, shared by the result store and the engines' output:
// identifiers that close themselves, and scalar attributes and datasets read and written with
// errors turned into exceptions.

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include <hdf5.h>

namespace ptdoe::h5 {

// Any HDF5 failure (a missing, truncated or foreign file; a missing attribute).
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Owns an HDF5 identifier and closes it with the matching function.
class Handle {
 public:
  Handle() = default;
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& other) noexcept : id_(other.id_), close_(other.close_) { other.id_ = -1; }
  Handle& operator=(Handle&& other) noexcept {
    reset();
    id_ = other.id_;
    close_ = other.close_;
    other.id_ = -1;
    return *this;
  }
  ~Handle() { reset(); }
  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }

 private:
  void reset() {
    if (id_ >= 0 && close_ != nullptr) close_(id_);
    id_ = -1;
  }
  hid_t id_ = -1;
  herr_t (*close_)(hid_t) = nullptr;
};

void check(herr_t status, const std::string& what);
Handle checked(hid_t id, herr_t (*close)(hid_t), const std::string& what);
// HDF5 prints its error stack by default; callers report errors themselves.
void silence_hdf5();

Handle create_group(hid_t parent, const std::string& name);
Handle open_group(hid_t parent, const std::string& name);
bool has_link(hid_t parent, const std::string& name);

void write_scalar(hid_t object, const std::string& name, hid_t type, const void* value);
void write_double(hid_t object, const std::string& name, double value);
void write_int(hid_t object, const std::string& name, long long value);
void write_uint64(hid_t object, const std::string& name, std::uint64_t value);
void write_string(hid_t object, const std::string& name, const std::string& value);
// Text of any length: an attribute when short, a scalar string dataset of that name when longer
// than an object header can hold (a plan with long comments, a long error message).
void write_text(hid_t object, const std::string& name, const std::string& value);
// Reads what write_text wrote (and a plain string attribute).
std::string read_text(hid_t object, const std::string& name);
// A one-dimensional attribute of fixed-length UTF-8 strings, null-padded to the longest (h5py
// reads it as an array of bytes, `.astype(str)` makes them text; hdf5r as a character vector); a
// list over 16 KiB becomes a dataset of the same strings. The reader takes either and refuses
// anything else.
void write_string_array(hid_t object, const std::string& name, const std::vector<std::string>& values);
std::vector<std::string> read_string_array(hid_t object, const std::string& name);
std::vector<std::string> attribute_names(hid_t object);
std::vector<std::string> link_names(hid_t group);  // the members of a group, by name
Handle open_attribute(hid_t object, const std::string& name);
double read_double(hid_t object, const std::string& name);
long long read_int(hid_t object, const std::string& name);
std::uint64_t read_uint64(hid_t object, const std::string& name);
std::string read_string(hid_t object, const std::string& name);

// A rows x cols dataset of `type` (cols = 1 for a vector).
void write_matrix(hid_t parent, const std::string& name, hid_t type, const void* data, std::size_t rows, std::size_t cols);
// The whole dataset as doubles, or as 64-bit integers.
std::vector<double> read_doubles(hid_t parent, const std::string& name);
std::vector<long long> read_integers(hid_t parent, const std::string& name);

}  // namespace ptdoe::h5
