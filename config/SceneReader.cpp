// Reading a scene: parse the YAML, apply the overrides, walk the schema section by section,
// then fill the derived defaults and check the constraints between keys (SceneConstraints.cpp).
#include "config/ReadContext.hpp"
#include "config/SceneConstraints.hpp"
#include "config/SceneError.hpp"
#include "config/SceneFile.hpp"
#include "config/SceneOverrides.hpp"
#include "config/SceneSchema.hpp"
#include "config/SceneText.hpp"
#include "config/ShortestNumber.hpp"

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <type_traits>

namespace csm::config {
namespace {

std::string describe(const Range& r) {
  if (r.hi == kInf) return std::string(r.lo_open ? "> " : ">= ") + shortest_text(r.lo);
  return std::string("in ") + (r.lo_open ? "(" : "[") + shortest_text(r.lo) + ", " +
         shortest_text(r.hi) + (r.hi_open ? ")" : "]");
}

/// What a node holds, for "expected X, got Y" messages.
std::string describe(const YAML::Node& node) {
  if (node.IsMap()) return "a map";
  if (node.IsSequence()) return "a sequence";
  if (node.IsNull()) return "no value";
  if (node.Tag() == "!") return "the quoted string '" + excerpt(node.Scalar()) + "'";
  return "'" + excerpt(node.Scalar()) + "'";
}

/// A scalar written as a number, flag or name: a quoted string is text, never a number.
void require_plain_scalar(const ReadContext& ctx, const std::string& path, const YAML::Node& node,
                          const char* expected) {
  if (!node.IsScalar() || node.Tag() == "!")
    ctx.fail(path, node, std::string("expected ") + expected + ", got " + describe(node));
}

template <class T>
T convert(const ReadContext& ctx, const std::string& path, const YAML::Node& node,
          const char* expected) {
  require_plain_scalar(ctx, path, node, expected);
  try {
    return node.as<T>();
  } catch (const YAML::Exception&) {
    ctx.fail(path, node, std::string("expected ") + expected + ", got " + describe(node));
  }
}

void check_range(const ReadContext& ctx, const std::string& path, const YAML::Node& node,
                 double value, const Range& range) {
  if (!std::isfinite(value)) ctx.fail(path, node, "must be finite, got " + describe(node));
  if (!range.contains(value))
    ctx.fail(path, node, "must be " + describe(range) + ", got " + excerpt(node.Scalar()));
}

void read_value(const ReadContext& ctx, const std::string& path, const YAML::Node& node,
                const Range& range, double& field) {
  field = convert<double>(ctx, path, node, "a number");
  check_range(ctx, path, node, field, range);
}

template <class Int>
requires std::is_integral_v<Int>
void read_value(const ReadContext& ctx, const std::string& path, const YAML::Node& node,
                const Range& range, Int& field) {
  // Read wide first, so that a huge integer is reported as out of range, not as a non-integer.
  const auto wide = convert<long long>(ctx, path, node, "an integer");
  check_range(ctx, path, node, static_cast<double>(wide), range);
  if (wide < std::numeric_limits<Int>::min() || wide > std::numeric_limits<Int>::max())
    ctx.fail(path, node, "is too large, got " + excerpt(node.Scalar()));
  field = static_cast<Int>(wide);
}

void read_value(const ReadContext& ctx, const std::string& path, const YAML::Node& node,
                const Range&, bool& field) {
  field = convert<bool>(ctx, path, node, "true or false");
}

void read_value(const ReadContext& ctx, const std::string& path, const YAML::Node& node,
                const Range&, std::string& field) {
  if (!node.IsScalar()) ctx.fail(path, node, "expected a string, got " + describe(node));
  field = node.Scalar();
}

template <class Enum>
requires std::is_enum_v<Enum>
void read_value(const ReadContext& ctx, const std::string& path, const YAML::Node& node,
                const Range&, Enum& field) {
  const auto names = choices(Enum{});
  std::string list;
  for (const std::string_view n : names) list += (list.empty() ? "" : ", ") + std::string(n);
  if (!node.IsScalar()) ctx.fail(path, node, "expected one of " + list + ", got " + describe(node));
  const auto it = std::find(names.begin(), names.end(), node.Scalar());
  if (it == names.end()) ctx.fail(path, node, "must be one of " + list + ", got " + describe(node));
  field = static_cast<Enum>(it - names.begin());
}

void read_value(const ReadContext& ctx, const std::string& path, const YAML::Node& node,
                const Range& range, std::array<int, 2>& field) {
  if (!node.IsSequence() || node.size() != 2)
    ctx.fail(path, node, "expected a pair [ix, iy] of integers, got " + describe(node));
  for (std::size_t i = 0; i < 2; ++i) read_value(ctx, path, node[i], range, field[i]);
}

/// Collects the key names a section declares.
struct NameLister {
  std::vector<std::string> names;
  template <class T>
  void operator()(std::string_view name, T&, const Range&, Presence) {
    names.emplace_back(name);
  }
  template <class Params>
  void section(std::string_view name, Params&) {
    names.emplace_back(name);
  }
};

/// Reads the keys of one map (the document or a section) into their fields.
class SectionReader {
 public:
  SectionReader(YAML::Node map, std::string prefix, ReadContext& ctx)
      : map_(std::move(map)), prefix_(std::move(prefix)), ctx_(ctx) {}

  /// Rejects keys the schema of `Params` does not declare, and keys given twice.
  template <class Params>
  void check_keys() const {
    Params sample;
    NameLister lister;
    declare(lister, sample);
    std::set<std::string> seen;
    for (const auto& entry : map_) {
      if (!entry.first.IsScalar())
        ctx_.fail(prefix_ + "?", entry.first,
                  "a key must be a plain name, got " + describe(entry.first));
      const std::string name = entry.first.Scalar();
      if (std::find(lister.names.begin(), lister.names.end(), name) == lister.names.end()) {
        const std::string hint = hint_for(name, lister.names);
        ctx_.fail(prefix_ + excerpt(name), entry.first,
                  "unknown key" + (hint.empty() ? "" : "; did you mean " + hint + "?"));
      }
      if (!seen.insert(name).second) ctx_.fail(prefix_ + name, entry.first, "given twice");
    }
  }

  template <class T>
  void operator()(std::string_view name, T& field, const Range& range, Presence presence) {
    const std::string path = prefix_ + std::string(name);
    const YAML::Node node = map_[std::string(name)];
    if (!node) {
      if (presence == Presence::required) ctx_.fail(path, map_, "is required but missing");
      return;
    }
    ctx_.note_given(path, node);
    // An empty value's mark points past its line; the key's mark is where the user looks.
    if (node.IsNull()) ctx_.fail(path, key_node(name), "has no value");
    read_value(ctx_, path, node, range, field);
  }

  template <class Params>
  void section(std::string_view name, Params& params) {
    const std::string path = prefix_ + std::string(name);
    YAML::Node node = map_[std::string(name)];
    if (!node || node.IsNull()) node = YAML::Node(YAML::NodeType::Map);
    if (!node.IsMap()) ctx_.fail(path, node, "expected a map of keys, got " + describe(node));
    SectionReader inner(node, path + ".", ctx_);
    inner.check_keys<Params>();
    declare(inner, params);
  }

 private:
  /// A close sibling key, else the same key in another section (a key put in the wrong place).
  [[nodiscard]] std::string hint_for(const std::string& name,
                                     const std::vector<std::string>& siblings) const {
    const std::string sibling = closest_key(name, siblings);
    if (!sibling.empty()) return prefix_ + sibling;
    for (const std::string& path : scene_key_paths())
      if (path.size() > name.size() && path.ends_with("." + name)) return path;
    return "";
  }

  [[nodiscard]] YAML::Node key_node(std::string_view name) const {
    for (const auto& entry : map_)
      if (entry.first.Scalar() == name) return entry.first;
    return map_;
  }

  YAML::Node map_;
  std::string prefix_;
  ReadContext& ctx_;
};

YAML::Node parse_document(const std::string& text, const std::string& label) {
  if (const int line = invalid_utf8_line(text))
    throw SceneError(label, line, "", "not UTF-8 text (a YAML scene is Unicode, UTF-8 encoded)");
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(text);
  } catch (const YAML::DeepRecursion& e) {
    throw SceneError(label, e.mark.line + 1, "",
                     "YAML nested deeper than " + std::to_string(e.depth() - 1) +
                         " levels; a scene is a map of sections of values");
  } catch (const YAML::ParserException& e) {
    throw SceneError(label, e.mark.line + 1, "", "YAML syntax error: " + e.msg);
  }
  if (documents.empty() || documents.front().IsNull())
    throw SceneError(label, 0, "", "the scene is empty");
  if (documents.size() > 1)
    throw SceneError(
        label, 0, "",
        "holds " + std::to_string(documents.size()) + " YAML documents; a scene is one");
  if (!documents.front().IsMap())
    throw SceneError(label, line_of(documents.front()), "",
                     "a scene must be a map of sections, got " + describe(documents.front()));
  return documents.front();
}

}  // namespace

Scene load_scene_text(const std::string& text, const Overrides& overrides,
                      const SceneOrigin& origin) {
  YAML::Node root = parse_document(text, origin.label);
  ReadContext ctx(origin.label, apply_overrides(root, overrides, origin.label));
  Scene scene;
  SectionReader reader(root, "", ctx);
  reader.check_keys<Scene>();
  declare(reader, scene);
  resolve(scene, ctx, origin.default_name);
  return scene;
}

Scene load_scene_file(const std::string& path, const Overrides& overrides) {
  if (std::filesystem::is_directory(path))
    throw SceneError(path, 0, "", "cannot read the scene file: it is a directory");
  std::ifstream in(path);
  if (!in)
    throw SceneError(path, 0, "",
                     std::string("cannot read the scene file: ") + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw SceneError(path, 0, "", "cannot read the scene file: read error");
  return load_scene_text(text.str(), overrides,
                         {path, std::filesystem::path(path).stem().string()});
}

}  // namespace csm::config
