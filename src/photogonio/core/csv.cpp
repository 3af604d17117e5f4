#include "photogonio/core/csv.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "photogonio/core/error.h"
#include "photogonio/core/input_file.h"

namespace photogonio {

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    out.push_back(trim(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

}  // namespace

bool CsvTable::has_column(const std::string& name) const {
  for (const auto& h : header)
    if (h == name) return true;
  return false;
}

std::size_t CsvTable::column_index(const std::string& name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  throw InputError(source, 0, name, "column is missing from the header");
}

double CsvTable::number(std::size_t row, std::size_t column) const {
  const std::string& field = rows.at(row).at(column);
  double value = 0.0;
  const char* first = field.data();
  const char* last = field.data() + field.size();
  // from_chars does not accept a leading '+'.
  if (first != last && *first == '+') ++first;
  const auto [ptr, ec] = std::from_chars(first, last, value);
  if (field.empty() || ec != std::errc() || ptr != last)
    throw InputError(source, row_line.at(row), header.at(column), "'" + field + "' is not a number");
  if (!std::isfinite(value))
    throw InputError(source, row_line.at(row), header.at(column), "'" + field + "' is not a finite number");
  return value;
}

std::vector<double> CsvTable::numbers(const std::string& column) const {
  const auto c = column_index(column);
  std::vector<double> out(rows.size());
  for (std::size_t r = 0; r < rows.size(); ++r) out[r] = number(r, c);
  return out;
}

std::string CsvTable::comment_value(const std::string& key) const {
  for (const auto& c : comments) {
    if (c.rfind(key, 0) != 0) continue;
    const std::string rest = trim(c.substr(key.size()));
    if (!rest.empty() && (rest[0] == ':' || rest[0] == '=')) return trim(rest.substr(1));
  }
  return "";
}

CsvTable parse_csv(const std::string& text, const std::string& source) {
  CsvTable table;
  table.source = source;
  std::istringstream in(text);
  std::string line;
  long line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string t = trim(line);
    if (t.empty()) continue;
    if (t[0] == '#') {
      table.comments.push_back(trim(t.substr(1)));
      continue;
    }
    auto fields = split(t);
    if (table.header.empty()) {
      table.header = std::move(fields);
      continue;
    }
    if (fields.size() != table.header.size())
      throw InputError(source, line_no, "",
                       "row has " + std::to_string(fields.size()) + " fields, the header has " +
                           std::to_string(table.header.size()));
    table.rows.push_back(std::move(fields));
    table.row_line.push_back(line_no);
  }
  if (table.header.empty()) throw InputError(source, 0, "", "no header line (the file is empty)");
  return table;
}

CsvTable read_csv(const std::filesystem::path& path) {
  return parse_csv(read_input_file(path, "a CSV file"), path.string());
}

std::string format_number(double value) {
  char buf[64];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, value);
  if (ec != std::errc()) return "nan";
  return std::string(buf, ptr);
}

CsvWriter::CsvWriter(std::vector<std::string> header) : header_(std::move(header)) {}

void CsvWriter::comment(const std::string& line) { comments_ += "# " + line + "\n"; }

void CsvWriter::row(const std::vector<std::string>& fields) {
  if (fields.size() != header_.size())
    throw std::logic_error("CsvWriter: row of " + std::to_string(fields.size()) + " fields for " +
                           std::to_string(header_.size()) + " columns");
  for (std::size_t i = 0; i < fields.size(); ++i) body_ += (i ? "," : "") + fields[i];
  body_ += "\n";
}

std::string CsvWriter::str() const {
  std::string out = comments_;
  for (std::size_t i = 0; i < header_.size(); ++i) out += (i ? "," : "") + header_[i];
  return out + "\n" + body_;
}

}  // namespace photogonio
