#include "symdyn/load.hpp"

#include <cctype>

#include "symdyn/error.hpp"
#include "symdyn/urdf_loader.hpp"
#include "symdyn/yaml_loader.hpp"

namespace symdyn {

bool is_urdf_path(const std::string& path) {
  const auto dot = path.rfind('.');
  if (dot == std::string::npos) return false;
  std::string ext = path.substr(dot + 1);
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return ext == "urdf" || ext == "xml";
}

Model load_model(const LoadOptions& o) {
  if (is_urdf_path(o.path)) return load_urdf_model(o);
  if (!o.base.empty() || !o.tip.empty() || !o.name.empty() || !o.gravity.empty())
    throw InputError({o.path, 0, 0},
                     "--base, --tip, --name and --gravity apply to URDF models only; a YAML "
                     "model declares its own name and gravity");
  return load_yaml_model(o.path);
}

}  // namespace symdyn
