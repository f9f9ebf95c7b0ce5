#pragma once
// Reader for shared/examples/*.expected.csv: frame,x,y,z,polygon_id,irradiance.

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "geometry/Vec3.h"

namespace penumbra::test {

struct ExpectedRow {
  int frame = 0;
  Vec3 p;
  int polygonId = 0;
  double irradiance = 0.0;
};

inline std::vector<ExpectedRow> readExpectedValues(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header
  std::vector<ExpectedRow> rows;
  while (std::getline(in, line)) {
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream fields(line);
    ExpectedRow row;
    fields >> row.frame >> row.p.x >> row.p.y >> row.p.z >> row.polygonId >> row.irradiance;
    if (fields) rows.push_back(row);
  }
  return rows;
}

inline double maximumValue(const std::vector<ExpectedRow>& rows) {
  double maximum = 0.0;
  for (const auto& row : rows) maximum = std::max(maximum, row.irradiance);
  return maximum;
}

}  // namespace penumbra::test
