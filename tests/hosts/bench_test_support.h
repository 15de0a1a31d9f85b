// Helpers shared by the tests that run whole benches: a fresh output folder per test and
// process, and sensors.csv read back as numbers.
#pragma once

#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace ftb::host::test {

/// sensors.csv as numbers; `column("speed")` finds the column whose header is "speed[unit]".
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  size_t column(const std::string& name) const {
    for (size_t k = 0; k < header.size(); ++k)
      if (header[k].rfind(name + "[", 0) == 0) return k;
    FAIL("no column " << name);
    return 0;
  }
};

inline Table readCsv(const std::filesystem::path& path) {
  Table t;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::stringstream hs(line);
  for (std::string cell; std::getline(hs, cell, ',');)
    t.header.push_back(cell);
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream ls(line);
    for (std::string cell; std::getline(ls, cell, ',');)
      row.push_back(std::stod(cell));
    t.rows.push_back(row);
  }
  return t;
}

/// An empty folder <tmp>/<prefix>_<pid>/<name> (removed first if a run left it).
inline std::filesystem::path freshOutDir(const std::string& prefix, const std::string& name) {
  const std::filesystem::path d =
      std::filesystem::temp_directory_path() / (prefix + "_" + std::to_string(getpid())) / name;
  std::filesystem::remove_all(d);
  return d;
}

}  // namespace ftb::host::test
