#include "ptdoe/doe/orthogonal_array.hpp"

#include <algorithm>
#include <cctype>
#include <stdexcept>

#include <fmt/format.h>

namespace ptdoe::doe {

GaloisField::GaloisField(int q) : q_(q), add_(static_cast<std::size_t>(q * q)), mul_(static_cast<std::size_t>(q * q)) {
  if (q != 2 && q != 3 && q != 4 && q != 5) throw std::invalid_argument("GF(q) is offered for q = 2, 3, 4, 5");
  for (int a = 0; a < q; ++a) {
    for (int b = 0; b < q; ++b) {
      if (q == 4) {
        // Polynomials over GF(2) modulo x^2 + x + 1, bit 1 the coefficient of x.
        add_[index(a, b)] = a ^ b;
        int product = 0;
        for (int bit = 0; bit < 2; ++bit) {
          if (b & (1 << bit)) product ^= a << bit;
        }
        if (product & 4) product ^= 0b111;  // x^2 = x + 1
        mul_[index(a, b)] = product;
      } else {
        add_[index(a, b)] = (a + b) % q;
        mul_[index(a, b)] = (a * b) % q;
      }
    }
  }
}

int GaloisField::inverse(int a) const {
  for (int b = 1; b < q_; ++b) {
    if (mul(a, b) == 1) return b;
  }
  throw std::domain_error("zero has no inverse");
}

std::optional<std::vector<int>> OrthogonalArray::interaction_columns(int a, int b) const {
  if (!has_interaction_columns()) return std::nullopt;
  const GaloisField field(field_order);
  const auto& u = generators.at(static_cast<std::size_t>(a - 1));
  const auto& v = generators.at(static_cast<std::size_t>(b - 1));
  std::vector<int> out;
  for (int lambda = 1; lambda < field_order; ++lambda) {
    std::vector<int> w(u.size());
    for (std::size_t i = 0; i < u.size(); ++i) w[i] = field.add(u[i], field.mul(lambda, v[i]));
    // Scale so that the last non-zero coefficient is 1, as the generators are stored.
    int last = 0;
    for (int c : w) {
      if (c != 0) last = c;
    }
    const int scale = field.inverse(last);
    for (int& c : w) c = field.mul(scale, c);
    const auto it = std::find(generators.begin(), generators.end(), w);
    out.push_back(static_cast<int>(it - generators.begin()) + 1);
  }
  std::sort(out.begin(), out.end());
  return out;
}

OrthogonalArray rao_hamming(int q, int k) {
  const GaloisField field(q);
  OrthogonalArray array;
  array.field_order = q;
  array.basic_columns = k;
  // Taguchi's order: columns grouped by the position of their last non-zero coefficient (which
  // is 1); inside a group the earlier coefficients count up with the first one fastest. For L27
  // this gives a, b, a+b, 2a+b, c, a+c, 2a+c, b+c, a+b+c, 2a+b+c, 2b+c, a+2b+c, 2a+2b+c.
  for (int last = 0; last < k; ++last) {
    int combinations = 1;
    for (int i = 0; i < last; ++i) combinations *= q;
    for (int code = 0; code < combinations; ++code) {
      std::vector<int> g(static_cast<std::size_t>(k), 0);
      int rest = code;
      for (int i = 0; i < last; ++i) {
        g[static_cast<std::size_t>(i)] = rest % q;
        rest /= q;
      }
      g[static_cast<std::size_t>(last)] = 1;
      array.generators.push_back(g);
    }
  }
  int runs = 1;
  for (int i = 0; i < k; ++i) runs *= q;
  array.levels.assign(array.generators.size(), q);
  for (int r = 0; r < runs; ++r) {
    // Run r = a q^(k-1) + b q^(k-2) + ...: the first basic digit changes slowest.
    std::vector<int> digits(static_cast<std::size_t>(k));
    int rest = r;
    for (int i = k - 1; i >= 0; --i) {
      digits[static_cast<std::size_t>(i)] = rest % q;
      rest /= q;
    }
    std::vector<int> row;
    for (const auto& g : array.generators) {
      int level = 0;
      for (int i = 0; i < k; ++i) level = field.add(level, field.mul(g[static_cast<std::size_t>(i)], digits[static_cast<std::size_t>(i)]));
      row.push_back(level);
    }
    array.rows.push_back(row);
  }
  array.name = fmt::format("L{}({}^{})", runs, q, array.generators.size());
  array.source = fmt::format("Rao-Hamming construction over GF({})", q);
  return array;
}

namespace {

// Taguchi's L12(2^11) as published (Minitab's catalogue of Taguchi designs), levels 1-based.
constexpr int kL12[12][11] = {
    {1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1}, {1, 1, 1, 1, 1, 2, 2, 2, 2, 2, 2},
    {1, 1, 2, 2, 2, 1, 1, 1, 2, 2, 2}, {1, 2, 1, 2, 2, 1, 2, 2, 1, 1, 2},
    {1, 2, 2, 1, 2, 2, 1, 2, 1, 2, 1}, {1, 2, 2, 2, 1, 2, 2, 1, 2, 1, 1},
    {2, 1, 2, 2, 1, 1, 2, 2, 1, 2, 1}, {2, 1, 2, 1, 2, 2, 2, 1, 1, 1, 2},
    {2, 1, 1, 2, 2, 2, 1, 2, 2, 1, 1}, {2, 2, 2, 1, 1, 1, 1, 2, 2, 1, 2},
    {2, 2, 1, 2, 1, 2, 1, 1, 1, 2, 2}, {2, 2, 1, 1, 2, 1, 2, 1, 2, 2, 1},
};

// Taguchi's L18(2^1 3^7) as published, levels 1-based.
constexpr int kL18[18][8] = {
    {1, 1, 1, 1, 1, 1, 1, 1}, {1, 1, 2, 2, 2, 2, 2, 2}, {1, 1, 3, 3, 3, 3, 3, 3},
    {1, 2, 1, 1, 2, 2, 3, 3}, {1, 2, 2, 2, 3, 3, 1, 1}, {1, 2, 3, 3, 1, 1, 2, 2},
    {1, 3, 1, 2, 1, 3, 2, 3}, {1, 3, 2, 3, 2, 1, 3, 1}, {1, 3, 3, 1, 3, 2, 1, 2},
    {2, 1, 1, 3, 3, 2, 2, 1}, {2, 1, 2, 1, 1, 3, 3, 2}, {2, 1, 3, 2, 2, 1, 1, 3},
    {2, 2, 1, 2, 3, 1, 3, 2}, {2, 2, 2, 3, 1, 2, 1, 3}, {2, 2, 3, 1, 2, 3, 2, 1},
    {2, 3, 1, 3, 2, 3, 1, 2}, {2, 3, 2, 1, 3, 1, 2, 3}, {2, 3, 3, 2, 1, 2, 3, 1},
};

// A difference scheme D(12, 12, 3) over Z3: for any two columns the entrywise differences take
// each of 0, 1, 2 four times. Found by a one-off backtracking search; its defining property is
// checked by the orthogonality test of L36.
constexpr int kDifferenceScheme12[12][12] = {
    {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}, {0, 0, 0, 1, 2, 1, 0, 2, 1, 2, 2, 1},
    {0, 0, 2, 2, 0, 1, 0, 1, 2, 1, 1, 2}, {0, 0, 1, 2, 1, 2, 2, 1, 0, 0, 2, 1},
    {0, 1, 0, 1, 1, 0, 2, 1, 2, 2, 0, 2}, {0, 1, 1, 0, 2, 1, 2, 0, 2, 1, 2, 0},
    {0, 1, 2, 2, 2, 0, 1, 0, 0, 2, 1, 1}, {0, 1, 2, 1, 0, 2, 2, 2, 1, 0, 1, 0},
    {0, 2, 1, 1, 0, 0, 1, 2, 0, 1, 2, 2}, {0, 2, 0, 2, 2, 2, 1, 1, 1, 1, 0, 0},
    {0, 2, 1, 0, 1, 2, 0, 0, 1, 2, 1, 2}, {0, 2, 2, 0, 1, 1, 1, 2, 2, 0, 0, 1},
};

// An array from a published table of 1-based levels.
template <std::size_t Rows, std::size_t Columns>
OrthogonalArray from_table(const int (&table)[Rows][Columns], std::string name, std::vector<int> levels, std::string source) {
  OrthogonalArray array;
  array.name = std::move(name);
  array.levels = std::move(levels);
  for (const auto& row : table) {
    std::vector<int> r;
    for (int v : row) r.push_back(v - 1);
    array.rows.push_back(r);
  }
  array.source = std::move(source);
  return array;
}

OrthogonalArray l12() {
  OrthogonalArray array = from_table(kL12, "L12(2^11)", std::vector<int>(11, 2),
                                     "Taguchi's published table (Plackett-Burman design); interactions spread over all columns");
  array.aliases = {"L12"};
  return array;
}

OrthogonalArray l18() {
  OrthogonalArray array = from_table(kL18, "L18(2^1 3^7)", {2, 3, 3, 3, 3, 3, 3, 3}, "Taguchi's published table");
  array.aliases = {"L18"};
  return array;
}

// L36(2^11 3^12) in Taguchi's layout (two-level columns 1-11, three-level columns 12-23, runs in
// triples that share a row of L12 and shift the three-level part by 0, 1, 2). Run 3i + s takes
// row i of L12 and row i of the difference scheme plus s (mod 3): every pair of columns is
// balanced because L12 is an OA, the shifts balance a two-level against a three-level column and
// the difference scheme balances two three-level columns.
OrthogonalArray l36() {
  OrthogonalArray array;
  array.name = "L36(2^11 3^12)";
  array.aliases = {"L36"};
  array.levels.assign(11, 2);
  array.levels.insert(array.levels.end(), 12, 3);
  for (int i = 0; i < 12; ++i) {
    for (int s = 0; s < 3; ++s) {
      std::vector<int> r;
      for (int v : kL12[i]) r.push_back(v - 1);
      for (int v : kDifferenceScheme12[i]) r.push_back((v + s) % 3);
      array.rows.push_back(r);
    }
  }
  array.source =
      "built from Taguchi's L12 and a difference scheme D(12,12,3), in Taguchi's column layout; the run "
      "order of the three-level part differs from Taguchi's printed table";
  return array;
}

OrthogonalArray with_aliases(OrthogonalArray array, std::vector<std::string> aliases) {
  array.aliases = std::move(aliases);
  return array;
}

std::string lower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

}  // namespace

const std::vector<OrthogonalArray>& catalogue() {
  static const std::vector<OrthogonalArray> arrays = [] {
    std::vector<OrthogonalArray> out;
    out.push_back(with_aliases(rao_hamming(2, 2), {"L4"}));
    out.push_back(with_aliases(rao_hamming(2, 3), {"L8"}));
    out.push_back(with_aliases(rao_hamming(3, 2), {"L9"}));
    out.push_back(l12());
    out.push_back(with_aliases(rao_hamming(2, 4), {"L16"}));
    out.push_back(with_aliases(rao_hamming(4, 2), {"L16'", "L16_4"}));
    out.push_back(l18());
    out.push_back(with_aliases(rao_hamming(5, 2), {"L25"}));
    out.push_back(with_aliases(rao_hamming(3, 3), {"L27"}));
    out.push_back(with_aliases(rao_hamming(2, 5), {"L32"}));
    out.push_back(l36());
    out.push_back(with_aliases(rao_hamming(2, 6), {"L64"}));
    out.push_back(with_aliases(rao_hamming(4, 3), {"L64'", "L64_4"}));
    out.push_back(with_aliases(rao_hamming(3, 4), {"L81"}));
    return out;
  }();
  return arrays;
}

const OrthogonalArray* find_array(const std::string& name) {
  const std::string wanted = lower(name);
  for (const auto& array : catalogue()) {
    if (lower(array.name) == wanted) return &array;
    for (const auto& alias : array.aliases) {
      if (lower(alias) == wanted) return &array;
    }
  }
  return nullptr;
}

std::vector<std::string> array_names() {
  std::vector<std::string> out;
  for (const auto& array : catalogue()) {
    out.push_back(array.name);
    out.insert(out.end(), array.aliases.begin(), array.aliases.end());
  }
  return out;
}

std::string offered_arrays() {
  std::vector<std::string> names;
  for (const auto& array : catalogue()) names.push_back(array.aliases.empty() ? array.name : array.aliases.front());
  return fmt::format("{}", fmt::join(names, ", "));
}

}  // namespace ptdoe::doe
