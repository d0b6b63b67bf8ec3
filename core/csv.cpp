#include "core/csv.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "core/input_limits.h"
#include "core/json_util.h"

namespace scaffold::core {

namespace {
std::string_view trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

// Reads one line without its '\n'; false at the end of input. Stops reading at max bytes
// (too_long), so a file without newlines cannot fill memory.
bool nextLine(std::streambuf& sb, std::string& line, std::size_t max, bool& too_long) {
  line.clear();
  too_long = false;
  for (;;) {
    const auto c = sb.sbumpc();
    if (c == std::streambuf::traits_type::eof()) return !line.empty();
    if (c == '\n') return true;
    if (line.size() == max) {
      too_long = true;
      return true;
    }
    line.push_back(static_cast<char>(c));
  }
}

std::string at(const std::string& source, std::size_t line) { return source + ":" + std::to_string(line) + ": "; }
}  // namespace

void readCsvRows(std::istream& in, const std::string& source, std::size_t columns,
                 const std::vector<std::string>& expected_header, std::size_t max_rows,
                 const std::function<void(const double*, std::size_t)>& on_row, std::vector<std::string>* header_out) {
  std::streambuf* sb = in.rdbuf();
  if (!sb) throw CsvError(source + ": cannot read");
  std::string line;
  std::vector<std::string_view> cells;
  std::vector<double> row(columns);
  std::size_t lineno = 0, rows = 0;
  bool first_record = true, too_long = false;
  try {
    while (nextLine(*sb, line, kMaxCsvLineBytes, too_long)) {
      ++lineno;
      if (too_long) throw CsvError(at(source, lineno) + "line is longer than the limit of 1000000 bytes");
      std::string_view s = line;
      if (lineno == 1 && s.substr(0, 3) == "\xEF\xBB\xBF") s.remove_prefix(3);  // UTF-8 byte-order mark
      s = trim(s);
      if (s.empty() || s[0] == '#') continue;
      cells.clear();
      for (std::size_t b = 0;;) {
        const auto e = s.find(',', b);
        cells.push_back(trim(s.substr(b, e == std::string_view::npos ? std::string_view::npos : e - b)));
        if (e == std::string_view::npos) break;
        b = e + 1;
      }
      if (first_record && !expected_header.empty() && cells.size() == expected_header.size() &&
          std::equal(cells.begin(), cells.end(), expected_header.begin())) {
        if (header_out) header_out->assign(cells.begin(), cells.end());
        first_record = false;
        continue;
      }
      // A first line of words, but not the header expected: said as such (a header with its
      // columns in another order read as "column 1: "omega" is not a number").
      if (first_record && !expected_header.empty() && std::none_of(cells.begin(), cells.end(), [](std::string_view c) {
            double v = 0;
            const char* b = c.data() + (!c.empty() && (c[0] == '+' || c[0] == '-'));
            return b < c.data() + c.size() && std::from_chars(b, c.data() + c.size(), v).ec != std::errc::invalid_argument;
          })) {
        std::string want;
        for (const auto& h : expected_header) want += (want.empty() ? "" : ",") + h;
        throw CsvError(at(source, lineno) + "the header " + quoteForMessage(s, 120) + " is not the expected \"" +
                       want + "\" (the columns must come in that order)");
      }
      first_record = false;
      if (cells.size() != columns)
        throw CsvError(at(source, lineno) + "expected " + std::to_string(columns) + " columns, found " +
                       std::to_string(cells.size()));
      for (std::size_t c = 0; c < columns; ++c) {
        const std::string_view cell = cells[c];
        double v = 0;
        const char* b = cell.data();
        const char* e = cell.data() + cell.size();
        if (!cell.empty() && *b == '+') ++b;
        const auto r = std::from_chars(b, e, v);
        const std::string where = at(source, lineno) + "column " + std::to_string(c + 1) + ": ";
        if (cell.empty() || (r.ec != std::errc() && r.ec != std::errc::result_out_of_range) || r.ptr != e)
          throw CsvError(where + quoteForMessage(cell) + " is not a number");
        if (r.ec == std::errc() && !std::isfinite(v)) throw CsvError(where + "value is not finite");
        // Out of a double's range both ways: far too large, or so small it would be read as 0.
        if (r.ec == std::errc::result_out_of_range && std::abs(std::strtod(std::string(cell).c_str(), nullptr)) < 1)
          throw CsvError(where + "value " + std::string(cell.substr(0, 60)) +
                         " is too small for a double (it would be read as 0); write 0 if that is meant");
        if (r.ec == std::errc::result_out_of_range || !(std::abs(v) <= kMaxAbsValue))
          throw CsvError(where + "value " + std::string(cell.substr(0, 60)) +  // parsed as a number: plain ASCII
                         " is outside the accepted range [-1e6, 1e6]");
        row[c] = v;
      }
      if (rows >= max_rows)
        throw CsvError(at(source, lineno) + "more than the limit of " + std::to_string(max_rows) + " rows");
      ++rows;
      on_row(row.data(), lineno);
    }
  } catch (const std::bad_alloc&) {
    throw CsvError(at(source, lineno) + "out of memory");
  }
  if (in.bad()) throw CsvError(source + ": read error");
}

CsvTable readCsv(std::istream& in, const std::string& source, std::size_t columns,
                 const std::vector<std::string>& expected_header, std::size_t max_rows) {
  CsvTable t;
  t.columns = columns;
  readCsvRows(in, source, columns, expected_header, max_rows,
              [&](const double* r, std::size_t) { t.values.insert(t.values.end(), r, r + columns); }, &t.header);
  return t;
}

std::vector<std::string> datasetCsvHeader() { return {"v", "omega", "a", "b", "c", "d", "target_v", "target_omega"}; }

Dataset readDatasetCsv(std::istream& in, const std::string& source, const std::string& name, int demo_id,
                       std::size_t max_rows) {
  Dataset d;
  d.name = name;
  readCsvRows(in, source, 8, datasetCsvHeader(), max_rows, [&](const double* r, std::size_t) {
    DataPoint p;
    for (int k = 0; k < kObsDim; ++k) p.z[k] = r[k];
    p.a = Act(r[6], r[7]);
    p.origin = {OriginKind::Demo, -1, -1, demo_id};
    d.points.push_back(p);
  });
  return d;
}

std::string datasetToCsv(const Dataset& d) {
  std::ostringstream os;
  os.precision(17);
  const auto h = datasetCsvHeader();
  for (std::size_t i = 0; i < h.size(); ++i) os << (i ? "," : "") << h[i];
  os << "\n";
  for (const auto& p : d.points) {
    for (int k = 0; k < kObsDim; ++k) os << p.z[k] << ",";
    os << p.a[0] << "," << p.a[1] << "\n";
  }
  return os.str();
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace scaffold::core
