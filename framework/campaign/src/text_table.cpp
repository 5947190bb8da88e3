#include "columba/campaign/text_table.hpp"

#include <algorithm>
#include <cmath>
#include <ostream>
#include <sstream>

#include "columba/error.hpp"

namespace columba::campaign {

namespace {

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (const char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

}  // namespace

TextTable TextTable::with_columns(const std::vector<std::string>& names) const {
  std::vector<std::size_t> picked;
  for (const auto& name : names) {
    const auto it = std::find(header_.begin(), header_.end(), name);
    if (it == header_.end()) {
      std::string known;
      for (const auto& column : header_) known += (known.empty() ? "" : ", ") + column;
      throw usage_error("no column '" + name + "'; columns: " + known);
    }
    picked.push_back(static_cast<std::size_t>(it - header_.begin()));
  }
  auto pick = [&](const std::vector<std::string>& row) {
    std::vector<std::string> cells;
    for (const std::size_t i : picked) cells.push_back(i < row.size() ? row[i] : std::string());
    return cells;
  };
  TextTable out(pick(header_));
  for (const auto& row : rows_) out.add_row(pick(row));
  return out;
}

TextTable TextTable::without_empty_columns() const {
  std::vector<std::string> kept;
  for (std::size_t i = 0; i < header_.size(); ++i)
    if (std::any_of(rows_.begin(), rows_.end(),
                    [i](const auto& row) { return i < row.size() && row[i] != "-"; }))
      kept.push_back(header_[i]);
  return with_columns(kept);
}

void TextTable::print(std::ostream& out, bool with_header) const {
  std::vector<std::size_t> width(header_.size(), 0);
  auto widen = [&](const std::vector<std::string>& row) {
    for (std::size_t i = 0; i < row.size() && i < width.size(); ++i)
      width[i] = std::max(width[i], row[i].size());
  };
  widen(header_);
  for (const auto& row : rows_) widen(row);
  auto line = [&](const std::vector<std::string>& row) {
    std::string text;
    for (std::size_t i = 0; i < row.size(); ++i) {
      text += row[i];
      if (i + 1 < row.size()) text += std::string(width[i] - row[i].size() + 2, ' ');
    }
    out << text << '\n';
  };
  if (with_header) {
    line(header_);
    std::vector<std::string> rule;
    for (const auto w : width) rule.emplace_back(w, '-');
    line(rule);
  }
  for (const auto& row : rows_) line(row);
}

void TextTable::print_markdown(std::ostream& out) const {
  auto line = [&](const std::vector<std::string>& row) {
    out << '|';
    for (const auto& cell : row) out << ' ' << cell << " |";
    out << '\n';
  };
  line(header_);
  out << '|';
  for (std::size_t i = 0; i < header_.size(); ++i) out << (i == 0 ? " --- |" : " ---: |");
  out << '\n';
  for (const auto& row : rows_) line(row);
}

void TextTable::print_csv(std::ostream& out) const {
  auto line = [&](const std::vector<std::string>& row) {
    for (std::size_t i = 0; i < row.size(); ++i) out << (i ? "," : "") << csv_field(row[i]);
    out << '\n';
  };
  line(header_);
  for (const auto& row : rows_) line(row);
}

std::string format_number(double value, int digits) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  std::ostringstream text;
  text.precision(digits);
  text << value;
  return text.str();
}

}  // namespace columba::campaign
