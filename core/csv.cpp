#include "core/csv.h"

#include <charconv>
#include <cmath>
#include <sstream>

namespace scaffold::core {

namespace {
std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : line) {
    if (c == ',') out.push_back(trim(cur)), cur.clear();
    else cur += c;
  }
  out.push_back(trim(cur));
  return out;
}
}  // namespace

CsvTable readCsv(std::istream& in, const std::string& source, std::size_t columns,
                 const std::vector<std::string>& expected_header, std::size_t max_rows) {
  CsvTable t;
  std::string line;
  std::size_t lineno = 0;
  bool first_record = true;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.size() > 1'000'000) throw CsvError(source + ":" + std::to_string(lineno) + ": line is too long");
    const std::string s = trim(line);
    if (s.empty() || s[0] == '#') continue;
    const auto cells = split(s);
    if (first_record && !expected_header.empty() && cells == expected_header) {
      t.header = cells;
      first_record = false;
      continue;
    }
    first_record = false;
    if (cells.size() != columns)
      throw CsvError(source + ":" + std::to_string(lineno) + ": expected " + std::to_string(columns) +
                     " columns, found " + std::to_string(cells.size()));
    std::vector<double> row(columns);
    for (std::size_t c = 0; c < columns; ++c) {
      const std::string& cell = cells[c];
      double v = 0;
      const char* b = cell.data();
      const char* e = cell.data() + cell.size();
      if (!cell.empty() && *b == '+') ++b;
      const auto r = std::from_chars(b, e, v);
      if (cell.empty() || r.ec != std::errc() || r.ptr != e)
        throw CsvError(source + ":" + std::to_string(lineno) + ": column " + std::to_string(c + 1) + ": \"" + cell +
                       "\" is not a number");
      if (!std::isfinite(v))
        throw CsvError(source + ":" + std::to_string(lineno) + ": column " + std::to_string(c + 1) +
                       ": value is not finite");
      row[c] = v;
    }
    if (t.rows.size() >= max_rows)
      throw CsvError(source + ":" + std::to_string(lineno) + ": more than " + std::to_string(max_rows) + " rows");
    t.rows.push_back(std::move(row));
  }
  if (in.bad()) throw CsvError(source + ": read error");
  return t;
}

std::vector<std::string> datasetCsvHeader() { return {"v", "omega", "a", "b", "c", "d", "target_v", "target_omega"}; }

Dataset readDatasetCsv(std::istream& in, const std::string& source, const std::string& name, int demo_id) {
  const CsvTable t = readCsv(in, source, 8, datasetCsvHeader());
  Dataset d;
  d.name = name;
  d.points.reserve(t.rows.size());
  for (const auto& r : t.rows) {
    DataPoint p;
    for (int k = 0; k < kObsDim; ++k) p.z[k] = r[static_cast<std::size_t>(k)];
    p.a = Act(r[6], r[7]);
    p.origin = {OriginKind::Demo, -1, -1, demo_id};
    d.points.push_back(p);
  }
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

}  // namespace scaffold::core
