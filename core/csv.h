// Strict CSV of numbers: comma-separated, one record per line, an optional header line of
// names, '#' comments and blank lines ignored. Text, NaN, infinities and wrong column counts
// are errors naming the file (or stream name) and the line.
#pragma once
#include <istream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/dataset.h"

namespace scaffold::core {

struct CsvTable {
  std::vector<std::string> header;  // empty when the input had none
  std::vector<std::vector<double>> rows;
};

class CsvError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// `expected_header` is the header that may appear on the first record line (case-sensitive);
// `columns` the number of values every row must have. max_rows bounds memory.
CsvTable readCsv(std::istream& in, const std::string& source, std::size_t columns,
                 const std::vector<std::string>& expected_header, std::size_t max_rows = 10'000'000);

// Dataset CSV: v,omega,a,b,c,d,target_v,target_omega.
std::vector<std::string> datasetCsvHeader();
Dataset readDatasetCsv(std::istream& in, const std::string& source, const std::string& name, int demo_id);
std::string datasetToCsv(const Dataset& d);

}  // namespace scaffold::core
