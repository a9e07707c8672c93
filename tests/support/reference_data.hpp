// Header-only loader for the reference-case JSON files in tests/data/reference/ (yaml-cpp parses JSON).
//
//   auto file = symdyn::test::ReferenceFile::load_reference("reference_cases_puma560.json");
//   for (const auto& c : file.cases_with_prefix("rtbpy_")) { c.vec("q"); c.mat("kdl_M"); c.gravity(); }
//
// Arrays come back as std::vector<double>; 2-D arrays (M, C) are flattened row-major. Missing keys throw.
#pragma once

#include <array>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#ifndef SYMDYN_TEST_DATA
#error "SYMDYN_TEST_DATA must be defined (tests/CMakeLists.txt sets it to the tests/data directory)"
#endif

namespace symdyn::test {

inline std::string test_data_dir() { return SYMDYN_TEST_DATA; }
inline std::string reference_path(const std::string& file_name) { return test_data_dir() + "/reference/" + file_name; }
inline std::string urdf_path(const std::string& file_name) { return test_data_dir() + "/urdf/" + file_name; }

class ReferenceCase {
 public:
  explicit ReferenceCase(YAML::Node node) : node_(std::move(node)) {}

  std::string id() const { return str("id"); }
  bool has(const std::string& key) const { return static_cast<bool>(node_[key]); }

  std::string str(const std::string& key) const { return at(key).as<std::string>(); }
  double num(const std::string& key) const { return at(key).as<double>(); }
  bool flag(const std::string& key) const { return at(key).as<bool>(); }

  // 1-D array of numbers. A 2-D array is flattened row-major.
  std::vector<double> vec(const std::string& key) const {
    std::vector<double> out;
    flatten(at(key), key, out);
    return out;
  }
  // 2-D array flattened row-major (n*n for a matrix); same as vec() but documents intent.
  std::vector<double> mat(const std::string& key) const { return vec(key); }

  // The physical gravity vector of the case ("gravity_vector").
  std::array<double, 3> gravity() const {
    const std::vector<double> g = vec("gravity_vector");
    if (g.size() != 3) throw std::runtime_error("reference case " + id() + ": gravity_vector must have 3 entries");
    return {g[0], g[1], g[2]};
  }

  const YAML::Node& node() const { return node_; }

 private:
  YAML::Node at(const std::string& key) const {
    YAML::Node n = node_[key];
    if (!n) throw std::runtime_error("reference case " + (key == "id" ? std::string("?") : id()) + ": no key '" + key + "'");
    return n;
  }
  static void flatten(const YAML::Node& n, const std::string& key, std::vector<double>& out) {
    if (n.IsSequence()) {
      for (const YAML::Node& e : n) flatten(e, key, out);
    } else if (n.IsScalar()) {
      out.push_back(n.as<double>());
    } else {
      throw std::runtime_error("reference data: key '" + key + "' is not a (nested) array of numbers");
    }
  }
  YAML::Node node_;
};

class ReferenceFile {
 public:
  static ReferenceFile load(const std::string& path) {
    YAML::Node root;
    try {
      root = YAML::LoadFile(path);
    } catch (const YAML::Exception& e) {
      throw std::runtime_error("could not load reference file '" + path + "': " + e.what());
    }
    if (!root["cases"] || !root["cases"].IsSequence())
      throw std::runtime_error("reference file '" + path + "' has no 'cases' array");
    return ReferenceFile(root);
  }
  // A file in tests/data/reference/.
  static ReferenceFile load_reference(const std::string& file_name) { return load(reference_path(file_name)); }

  std::string note() const { return root_["note"] ? root_["note"].as<std::string>() : std::string(); }

  std::vector<ReferenceCase> cases() const {
    std::vector<ReferenceCase> out;
    for (const YAML::Node& c : root_["cases"]) out.emplace_back(c);
    return out;
  }
  std::vector<ReferenceCase> cases_with_prefix(const std::string& prefix) const {
    std::vector<ReferenceCase> out;
    for (const YAML::Node& c : root_["cases"]) {
      const std::string id = c["id"].as<std::string>();
      if (id.compare(0, prefix.size(), prefix) == 0) out.emplace_back(c);
    }
    return out;
  }
  ReferenceCase get(const std::string& id) const {
    for (const YAML::Node& c : root_["cases"])
      if (c["id"].as<std::string>() == id) return ReferenceCase(c);
    throw std::runtime_error("no reference case with id '" + id + "'");
  }

 private:
  explicit ReferenceFile(YAML::Node root) : root_(std::move(root)) {}
  YAML::Node root_;
};

}  // namespace symdyn::test
