#include "io/csv.hpp"

#include <fmt/format.h>

#include <cassert>
#include <fstream>
#include <sstream>

#include "io/error.hpp"

namespace etank::io {

CsvWriter::CsvWriter(std::ostream& out, const std::vector<std::string>& columns)
    : out_(out), columns_(columns.size()) {
  for (std::size_t i = 0; i < columns.size(); ++i) out_ << (i ? "," : "") << columns[i];
  out_ << '\n';
}

void CsvWriter::separator() {
  if (fields_in_row_++ > 0) out_ << ',';
}

CsvWriter& CsvWriter::operator<<(double value) {
  separator();
  out_ << fmt::format("{}", value);
  return *this;
}

CsvWriter& CsvWriter::operator<<(long long value) {
  separator();
  out_ << value;
  return *this;
}

CsvWriter& CsvWriter::operator<<(std::string_view text) {
  assert(text.find_first_of(",\"\n") == std::string_view::npos);
  separator();
  out_ << text;
  return *this;
}

void CsvWriter::end_row() {
  assert(fields_in_row_ == columns_ && "CSV row width differs from the header");
  out_ << '\n';
  fields_in_row_ = 0;
}

namespace {
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream stream(line);
  std::string field;
  while (std::getline(stream, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}
}  // namespace

std::size_t CsvTable::column(std::string_view name) const {
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return i;
  }
  throw UserError("CSV has no column '" + std::string(name) + "'");
}

CsvTable read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw UserError("cannot read " + path);
  CsvTable table;
  std::string line;
  if (!std::getline(in, line)) throw UserError(path + " is empty (expected a CSV header)");
  table.header = split(line);
  std::size_t line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty()) continue;
    auto fields = split(line);
    if (fields.size() != table.header.size()) {
      throw UserError(path + ":" + std::to_string(line_number) + ": " + std::to_string(fields.size()) +
                      " fields, header has " + std::to_string(table.header.size()));
    }
    table.rows.push_back(std::move(fields));
  }
  return table;
}

}  // namespace etank::io
