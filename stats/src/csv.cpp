#include "ptdoe/stats/csv.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "ptdoe/stats/text.hpp"

namespace ptdoe::stats {
namespace {

std::string trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string::npos) return {};
  const auto last = text.find_last_not_of(" \t\r");
  return text.substr(first, last - first + 1);
}

}  // namespace

int CsvTable::column(const std::string& name) const {
  const auto it = std::find(header.begin(), header.end(), name);
  return it == header.end() ? -1 : static_cast<int>(it - header.begin());
}

bool CsvTable::empty_cell(std::size_t row, int col) const {
  const auto& cells = rows.at(row);
  return static_cast<std::size_t>(col) >= cells.size() || trim(cells[static_cast<std::size_t>(col)]).empty();
}

double CsvTable::number(std::size_t row, int col) const {
  const std::string where = file + ":" + std::to_string(lines.at(row)) + ": column " + header.at(static_cast<std::size_t>(col));
  if (empty_cell(row, col)) throw CsvError(where + ": the value is missing");
  const std::string text = trim(rows[row][static_cast<std::size_t>(col)]);
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || !std::isfinite(value)) {
    throw CsvError(where + ": '" + text + "' is not a number");
  }
  return value;
}

CsvTable parse_csv(const std::string& text, const std::string& file) {
  if (const auto bad = first_invalid_utf8(text)) {
    throw CsvError(file + ":" + std::to_string(bad->line) + ":" + std::to_string(bad->column) + ": " + describe_invalid_utf8(text, *bad));
  }
  CsvTable table;
  table.file = file;
  std::vector<std::string> cells;
  std::string cell;
  bool quoted = false;
  bool any = false;
  int line = 1;
  int row_line = 1;
  auto end_row = [&] {
    cells.push_back(cell);
    cell.clear();
    const bool blank = cells.size() == 1 && trim(cells[0]).empty();
    if (!blank) {
      if (table.header.empty()) {
        for (auto& c : cells) table.header.push_back(trim(c));
      } else {
        if (cells.size() > table.header.size()) {
          throw CsvError(file + ":" + std::to_string(row_line) + ": " + std::to_string(cells.size()) +
                         " cells, but the header has " + std::to_string(table.header.size()));
        }
        table.rows.push_back(cells);
        table.lines.push_back(row_line);
      }
    }
    cells.clear();
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    any = true;
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        if (c == '\n') ++line;
        cell += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      cells.push_back(cell);
      cell.clear();
    } else if (c == '\n') {
      end_row();
      ++line;
      row_line = line;
    } else {
      cell += c;
    }
  }
  if (quoted) throw CsvError(file + ":" + std::to_string(row_line) + ": a quoted cell is not closed");
  if (any && (!cell.empty() || !cells.empty())) end_row();
  if (table.header.empty()) throw CsvError(file + ": the table is empty (no header line)");
  return table;
}

CsvTable read_csv(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CsvError(path + ": cannot read the file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse_csv(buffer.str(), path);
}

}  // namespace ptdoe::stats
