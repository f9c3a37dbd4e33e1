#include "config/SceneOverrides.hpp"

#include "config/SceneError.hpp"

#include <algorithm>
#include <numeric>

namespace csm::config {
namespace {

/// Levenshtein distance, for the "did you mean" hint of a mistyped key.
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), 0);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

/// The first key inside section `path`, or "" when `path` is not a section.
std::string first_key_under(const std::string& path, const std::vector<std::string>& keys) {
  const auto it = std::find_if(keys.begin(), keys.end(),
                               [&](const std::string& k) { return k.rfind(path + ".", 0) == 0; });
  return it == keys.end() ? std::string() : *it;
}

/// The section map `name` of `root`, created when absent; a section that is not a map is an error
/// of the scene text, reported as such.
YAML::Node section_of(YAML::Node& root, const std::string& name, const std::string& label) {
  if (!root[name] || root[name].IsNull()) root[name] = YAML::Node(YAML::NodeType::Map);
  YAML::Node section = root[name];
  if (!section.IsMap())
    throw SceneError(label, section.Mark().line + 1, name, "expected a map of keys");
  return section;
}

YAML::Node parse_value(const std::string& argument, const std::string& key,
                       const std::string& text) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw SceneError("--set " + argument, 0, key, "the value is not valid YAML: " + e.msg);
  }
}

}  // namespace

std::string closest_key(const std::string& name, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_distance = 3;
  for (const std::string& c : candidates) {
    const std::size_t d = edit_distance(name, c);
    if (d < best_distance) {
      best = c;
      best_distance = d;
    }
  }
  return best;
}

std::map<std::string, std::string> apply_overrides(YAML::Node& root, const Overrides& overrides,
                                                   const std::string& label) {
  const std::vector<std::string> keys = scene_key_paths();
  std::map<std::string, std::string> origin;
  for (const std::string& argument : overrides) {
    const std::size_t eq = argument.find('=');
    if (eq == std::string::npos || eq == 0)
      throw SceneError("--set " + argument, 0, "", "expected key.path=value");
    const std::string key = argument.substr(0, eq);
    if (std::find(keys.begin(), keys.end(), key) == keys.end()) {
      const std::string example = first_key_under(key, keys);
      if (!example.empty())
        throw SceneError("--set " + argument, 0, key,
                         "is a section; --set takes one key, e.g. " + example);
      const std::string hint = closest_key(key, keys);
      throw SceneError("--set " + argument, 0, key,
                       "unknown key" + (hint.empty() ? "" : "; did you mean " + hint + "?"));
    }
    if (origin.count(key))
      throw SceneError("--set " + argument, 0, key,
                       "overridden twice (also by --set " + origin[key] + ")");
    origin[key] = argument;
    const YAML::Node value = parse_value(argument, key, argument.substr(eq + 1));
    const std::size_t dot = key.find('.');
    if (dot == std::string::npos) {
      root[key] = value;
    } else {
      YAML::Node section = section_of(root, key.substr(0, dot), label);
      section[key.substr(dot + 1)] = value;
    }
  }
  return origin;
}

}  // namespace csm::config
