#include "rcac/common/csv.hpp"

#include "rcac/common/io.hpp"

#include <set>

namespace rcac {
namespace {

std::vector<std::string> split_fields(const std::string& line) {
  std::vector<std::string> out;
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    out.push_back(trim(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

void check_field(const std::string& f, const std::string& what) {
  if (f.empty()) throw InputError("trace", what + " is empty");
  if (f.find_first_of(",\"\n\r") != std::string::npos)
    throw InputError("trace", what + " contains a comma, quote or line break: \"" + f + "\"");
  if (trim(f) != f) throw InputError("trace", what + " has leading or trailing white space: \"" + f + "\"");
}

}  // namespace

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> items;
  for (size_t start = 0; !text.empty();) {
    const size_t comma = text.find(',', start);
    items.push_back(text.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return items;
}

std::string table_to_csv(const Table& t) {
  if (t.columns.empty()) throw InputError("trace", "a table needs at least one column");
  std::set<std::string> seen;
  for (const auto& c : t.columns) {
    check_field(c, "column name");
    if (!seen.insert(c).second) throw InputError("trace", "duplicate column name \"" + c + "\"");
  }
  if (t.columns[0][0] == '#') throw InputError("trace", "the first column name starts with '#' (a comment)");
  std::string out;
  auto line = [&](const std::vector<std::string>& fields) {
    for (size_t i = 0; i < fields.size(); ++i) {
      if (i) out += ',';
      out += fields[i];
    }
    out += '\n';
  };
  line(t.columns);
  for (size_t r = 0; r < t.rows.size(); ++r) {
    const auto& row = t.rows[r];
    const std::string where = "row " + std::to_string(r);
    if (row.size() != t.columns.size())
      throw InputError("trace", where + ": expected " + std::to_string(t.columns.size()) + " fields, found " +
                                    std::to_string(row.size()));
    for (size_t i = 0; i < row.size(); ++i) check_field(row[i], where + " column " + t.columns[i]);
    if (row[0][0] == '#') throw InputError("trace", where + ": the first value starts with '#' (a comment)");
    line(row);
  }
  return out;
}

Table parse_csv(const std::string& text, const std::string& source) {
  Table t;
  bool have_header = false;
  size_t pos = 0;
  long line_no = 0;
  while (pos < text.size()) {
    ++line_no;
    const size_t nl = text.find('\n', pos);
    const std::string raw = text.substr(pos, nl == std::string::npos ? std::string::npos : nl - pos);
    pos = nl == std::string::npos ? text.size() : nl + 1;
    const std::string line = trim(raw);
    if (line.empty() || line[0] == '#') continue;
    // Every line written ends in '\n'; one without it was cut off (e.g. mid-number).
    if (nl == std::string::npos)
      throw InputError("trace", source + " line " + std::to_string(line_no) + ": truncated (no end of line)");
    std::vector<std::string> fields = split_fields(line);
    if (!have_header) {
      std::set<std::string> seen;
      for (const auto& c : fields) {
        if (c.empty()) throw InputError("trace", source + " line " + std::to_string(line_no) + ": empty column name");
        if (!seen.insert(c).second)
          throw InputError("trace", source + " line " + std::to_string(line_no) + ": duplicate column name \"" +
                                        c + "\"");
      }
      t.columns = std::move(fields);
      have_header = true;
      continue;
    }
    if (fields.size() != t.columns.size())
      throw InputError("trace", source + " line " + std::to_string(line_no) + ": expected " +
                                    std::to_string(t.columns.size()) + " fields, found " +
                                    std::to_string(fields.size()));
    t.rows.push_back(std::move(fields));
  }
  if (!have_header) throw InputError("trace", source + ": no header row");
  return t;
}

Table read_csv(const std::string& path) { return parse_csv(read_text_file(path, "trace"), path); }

}  // namespace rcac
