// Strict CSV of numbers: comma-separated, one record per line, an optional header line of
// names, '#' comments and blank lines ignored, a UTF-8 byte-order mark at the start skipped.
// Text, NaN, infinities, values beyond +-kMaxAbsValue (core/input_limits.h, the range every
// way in accepts) and wrong column counts are errors naming the file (or stream name) and
// the line. A line longer than 1 MB is refused as it is read, so memory stays bounded.
#pragma once
#include <functional>
#include <istream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/dataset.h"

namespace scaffold::core {

struct CsvTable {
  std::vector<std::string> header;  // empty when the input had none
  std::size_t columns = 0;
  std::vector<double> values;       // row-major, columns per row
  std::size_t rows() const { return columns ? values.size() / columns : 0; }
  const double* row(std::size_t i) const { return values.data() + i * columns; }
};

class CsvError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

constexpr std::size_t kMaxCsvLineBytes = 1'000'000;

// Calls on_row(values, line number) for each record. `expected_header` is the header that may
// appear on the first record line (case-sensitive); `columns` the number of values every row
// must have; at most max_rows rows.
void readCsvRows(std::istream& in, const std::string& source, std::size_t columns,
                 const std::vector<std::string>& expected_header, std::size_t max_rows,
                 const std::function<void(const double* row, std::size_t line)>& on_row,
                 std::vector<std::string>* header_out = nullptr);
CsvTable readCsv(std::istream& in, const std::string& source, std::size_t columns,
                 const std::vector<std::string>& expected_header, std::size_t max_rows = 10'000'000);

// Dataset CSV: v,omega,a,b,c,d,target_v,target_omega; at most max_rows rows (a session holds
// at most 2,000,000 points per dataset).
std::vector<std::string> datasetCsvHeader();
Dataset readDatasetCsv(std::istream& in, const std::string& source, const std::string& name, int demo_id,
                       std::size_t max_rows = 2'000'000);
std::string datasetToCsv(const Dataset& d);

// A text field as RFC 4180 writes it: as it is, or in double quotes (quotes doubled) when it
// holds a comma, a quote or a line break.
std::string csvField(const std::string& s);

}  // namespace scaffold::core
