// tests/support/reference_data.hpp: reads the CSV reference vectors in tests/data/
// (written by tests/data/generate_rotations.py with scipy, checked against transforms3d).
#pragma once

#include <Eigen/Core>

#include <array>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace rtf_test {

/// Rows of a CSV file as strings; '#' lines and the header row are skipped.
inline std::vector<std::vector<std::string>> read_csv(const std::string& name) {
  const std::string path = std::string(RTF_TEST_DATA_DIR) + "/" + name;
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open reference data " + path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    std::vector<std::string> fields;
    std::stringstream ss(line);
    std::string field;
    while (std::getline(ss, field, ',')) fields.push_back(field);
    rows.push_back(fields);
  }
  return rows;
}

struct ReferenceRotation {
  Eigen::Matrix3d matrix;
  Eigen::Vector4d xyzw;
  Eigen::Vector3d rotation_vector;
};

inline std::vector<ReferenceRotation> reference_rotations() {
  std::vector<ReferenceRotation> out;
  for (const auto& row : read_csv("rotations.csv")) {
    ReferenceRotation r;
    for (int i = 0; i < 9; ++i) r.matrix(i / 3, i % 3) = std::stod(row[static_cast<std::size_t>(1 + i)]);
    for (int i = 0; i < 4; ++i) r.xyzw(i) = std::stod(row[static_cast<std::size_t>(10 + i)]);
    for (int i = 0; i < 3; ++i) r.rotation_vector(i) = std::stod(row[static_cast<std::size_t>(14 + i)]);
    out.push_back(r);
  }
  return out;
}

struct ReferenceEuler {
  std::size_t rotation;
  std::string sequence;  // e.g. "intrinsic_zyz", "extrinsic_xyz"
  std::array<double, 3> angles;
};

inline std::vector<ReferenceEuler> reference_euler() {
  std::vector<ReferenceEuler> out;
  for (const auto& row : read_csv("euler.csv")) {
    out.push_back({std::stoul(row[0]), row[1], {std::stod(row[2]), std::stod(row[3]), std::stod(row[4])}});
  }
  return out;
}

}  // namespace rtf_test
