#pragma once
// Minimal CSV writing: a header, then rows of numbers and short strings. Doubles are printed in the
// shortest form that reads back to the same value, so CSVs are exact records, not rounded summaries.
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace etank::io {

class CsvWriter {
 public:
  CsvWriter(std::ostream& out, const std::vector<std::string>& columns);

  CsvWriter& operator<<(double value);
  CsvWriter& operator<<(long long value);
  CsvWriter& operator<<(int value) { return *this << static_cast<long long>(value); }
  CsvWriter& operator<<(std::size_t value) { return *this << static_cast<long long>(value); }
  CsvWriter& operator<<(bool value) { return *this << static_cast<long long>(value ? 1 : 0); }
  CsvWriter& operator<<(std::string_view text);  // must not contain commas, quotes or newlines
  void end_row();  // asserts the row has exactly as many fields as the header

  std::size_t columns() const { return columns_; }

 private:
  void separator();
  std::ostream& out_;
  std::size_t columns_;
  std::size_t fields_in_row_ = 0;
};

// Reads a CSV written by CsvWriter (no quoting). Throws UserError naming the path on malformed content.
struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::size_t column(std::string_view name) const;  // throws UserError if absent
};
CsvTable read_csv(const std::string& path);

}  // namespace etank::io
