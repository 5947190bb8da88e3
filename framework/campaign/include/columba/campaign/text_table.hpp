#pragma once
// A plain-text table with aligned columns, for the CLI's listings and summaries, and the same rows
// as Markdown or CSV for reports.

#include <iosfwd>
#include <string>
#include <vector>

namespace columba::campaign {

class TextTable {
 public:
  explicit TextTable(std::vector<std::string> header) : header_(std::move(header)) {}
  void add_row(std::vector<std::string> row) { rows_.push_back(std::move(row)); }
  bool empty() const { return rows_.empty(); }
  const std::vector<std::string>& header() const { return header_; }

  // The same rows with only the named columns, in the order named; a name the header lacks is a
  // usage error listing the columns.
  TextTable with_columns(const std::vector<std::string>& names) const;
  // The same without the columns whose every row reads "-" (nothing to show).
  TextTable without_empty_columns() const;

  void print(std::ostream& out, bool with_header = true) const;  // aligned columns
  void print_markdown(std::ostream& out) const;                  // | a | b |
  void print_csv(std::ostream& out) const;

 private:
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

// A number with `digits` significant digits ("1.2346e-09", "125.2").
std::string format_number(double value, int digits = 6);

}  // namespace columba::campaign
