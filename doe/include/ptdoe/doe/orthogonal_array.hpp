#pragma once
// Orthogonal arrays: Rao-Hamming arrays over GF(q) in Taguchi's standard column order, and the
// mixed-level arrays L12, L18 and L36 carried as tables.

#include <optional>
#include <string>
#include <vector>

namespace ptdoe::doe {

// Arithmetic in GF(q) for q = 2, 3, 4, 5. Elements are 0..q-1; for GF(4) the element 2 is the
// root x of x^2 + x + 1 and 3 is x + 1, so addition is bitwise exclusive or.
class GaloisField {
 public:
  explicit GaloisField(int q);
  int order() const { return q_; }
  int add(int a, int b) const { return add_[index(a, b)]; }
  int mul(int a, int b) const { return mul_[index(a, b)]; }
  int inverse(int a) const;

 private:
  int index(int a, int b) const { return a * q_ + b; }
  int q_;
  std::vector<int> add_;
  std::vector<int> mul_;
};

class OrthogonalArray {
 public:
  std::string name;                  // canonical name such as "L27(3^13)"
  std::vector<std::string> aliases;  // other accepted spellings ("L27")
  std::vector<int> levels;           // number of levels of each column
  std::vector<std::vector<int>> rows;  // rows[run][column], levels 0-based
  // Rao-Hamming arrays only: the field order, the number of basic columns, and each column's
  // coefficient vector over GF(q) (level = sum of coefficient * basic digit).
  int field_order = 0;
  int basic_columns = 0;
  std::vector<std::vector<int>> generators;
  std::string source;  // how the array was obtained

  int runs() const { return static_cast<int>(rows.size()); }
  int columns() const { return static_cast<int>(levels.size()); }
  bool has_interaction_columns() const { return field_order > 0; }
  // 1-based columns that carry the interaction of 1-based columns a and b (q - 1 of them), or
  // nothing when the array does not confine interactions to columns (the mixed-level tables).
  std::optional<std::vector<int>> interaction_columns(int a, int b) const;
};

// Every array offered, smallest first.
const std::vector<OrthogonalArray>& catalogue();

// The array called `name` (canonical name or alias, case-insensitive), or nullptr.
const OrthogonalArray* find_array(const std::string& name);

// Every accepted array name (full names and their aliases), for suggestions.
std::vector<std::string> array_names();
// One short name per array of the catalogue ("L4, L8, L9, ..., L16', ..."), for messages.
std::string offered_arrays();

// Builds the Rao-Hamming array with q^k runs and (q^k - 1) / (q - 1) columns.
OrthogonalArray rao_hamming(int q, int k);

}  // namespace ptdoe::doe
