// Reading a scene: parse the YAML, apply the overrides, walk the schema section by section,
// then fill the derived defaults and check the constraints between keys.
#include "config/SceneError.hpp"
#include "config/SceneFile.hpp"
#include "config/SceneOverrides.hpp"
#include "config/SceneSchema.hpp"
#include "config/ShortestNumber.hpp"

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
  if (node.Tag() == "!") return "the quoted string '" + node.Scalar() + "'";
  return "'" + node.Scalar() + "'";
}

int line_of(const YAML::Node& node) { return node.Mark().line >= 0 ? node.Mark().line + 1 : 0; }

/// What the walk knows besides the document: where the text came from, which keys an override
/// set, and which keys were given (with their lines), for defaults and cross-key messages.
class ReadContext {
 public:
  ReadContext(std::string label, std::map<std::string, std::string> overridden)
      : label_(std::move(label)), overridden_(std::move(overridden)) {}

  [[noreturn]] void fail(const std::string& path, const YAML::Node& node,
                         const std::string& detail) const {
    fail_at(path, line_of(node), detail);
  }
  [[noreturn]] void fail_given(const std::string& path, const std::string& detail) const {
    const auto it = given_.find(path);
    fail_at(path, it == given_.end() ? 0 : it->second, detail);
  }
  void note_given(const std::string& path, const YAML::Node& node) { given_[path] = line_of(node); }
  [[nodiscard]] bool given(const std::string& path) const { return given_.count(path) > 0; }

 private:
  [[noreturn]] void fail_at(const std::string& path, int line, const std::string& detail) const {
    const auto it = overridden_.find(path);
    if (it != overridden_.end()) throw SceneError("--set " + it->second, 0, path, detail);
    throw SceneError(label_, line, path, detail);
  }

  std::string label_;
  std::map<std::string, std::string> overridden_;
  std::map<std::string, int> given_;
};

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
    ctx.fail(path, node, "must be " + describe(range) + ", got " + node.Scalar());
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
    ctx.fail(path, node, "is too large, got " + node.Scalar());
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
        ctx_.fail(prefix_ + name, entry.first,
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

/// min_increment <= initial_increment <= max_increment. The message blames the key the file gave,
/// so a user who only set initial_increment is pointed at it.
void order_increments(const SolverParams& solver, const ReadContext& ctx) {
  const auto blame = [&](const std::string& bound) {
    return ctx.given(bound) ? bound : std::string("solver.initial_increment");
  };
  const std::string values = " (min " + shortest_text(solver.min_increment) + ", initial " +
                             shortest_text(solver.initial_increment) + ", max " +
                             shortest_text(solver.max_increment) + ")";
  if (solver.min_increment > solver.initial_increment)
    ctx.fail_given(blame("solver.min_increment"),
                   "solver.min_increment must not exceed solver.initial_increment" + values);
  if (solver.max_increment < solver.initial_increment)
    ctx.fail_given(blame("solver.max_increment"),
                   "solver.max_increment must not be below solver.initial_increment" + values);
}

/// The gauge of path.control gauge: two node lines, the upper above the lower, in the specimen.
void check_gauge(const Scene& s, const ReadContext& ctx) {
  const PathParams& p = s.path;
  if (p.min_increment > p.max_increment)
    ctx.fail_given(ctx.given("path.min_increment") ? "path.min_increment" : "path.max_increment",
                   "path.min_increment must not exceed path.max_increment (min " +
                       shortest_text(p.min_increment) + ", max " + shortest_text(p.max_increment) +
                       ")");
  if (p.control != PathControl::gauge) return;
  if (!ctx.given("path.gauge_top") || !(p.gauge_top > p.gauge_bottom))
    ctx.fail_given(ctx.given("path.gauge_top") ? "path.gauge_top" : "path.control",
                   "path.control gauge needs path.gauge_top above path.gauge_bottom (got " +
                       shortest_text(p.gauge_bottom) + " and " + shortest_text(p.gauge_top) + ")");
  const double spacing = s.specimen.height / (2.0 * s.specimen.ny);
  for (const auto& [key, y] :
       {std::pair{"path.gauge_bottom", p.gauge_bottom}, std::pair{"path.gauge_top", p.gauge_top}}) {
    const double line = y / spacing;
    if (y > s.specimen.height || std::abs(line - std::round(line)) > 1e-9 * (2.0 * s.specimen.ny))
      ctx.fail_given(key, "must lie on a node line of the mesh, a multiple of height / (2 ny) = " +
                              shortest_text(spacing) + " m up to the height " +
                              shortest_text(s.specimen.height) + " m, got " + shortest_text(y));
  }
}

/// The defaults that depend on other keys, then the constraints that involve several keys.
void resolve(Scene& s, const ReadContext& ctx, const std::string& default_name) {
  if (!ctx.given("name")) s.name = default_name;
  // The name becomes a folder name (the default output folder out/<name>).
  if (s.name.empty() || s.name == "." || s.name == ".." ||
      s.name.find_first_of("/\\") != std::string::npos)
    ctx.fail_given("name",
                   "must be usable as a folder name (not empty, no '/'), got '" + s.name + "'");
  if (!ctx.given("preparation.pressure")) s.preparation.pressure = s.loading.confining_pressure;

  order_increments(s.solver, ctx);
  check_gauge(s, ctx);
  // The correction acceptance with no correction test would be the equilibrium one in disguise.
  if (s.solver.acceptance == Acceptance::correction && s.solver.correction_rtol == 0.0)
    ctx.fail_given(
        ctx.given("solver.correction_rtol") ? "solver.correction_rtol" : "solver.acceptance",
        "the correction acceptance needs solver.correction_rtol > 0 (got 0)");

  const auto& [ix, iy] = s.localisation.element;
  if (ix >= s.specimen.nx || iy >= s.specimen.ny)
    ctx.fail_given("localisation.element",
                   "[" + std::to_string(ix) + ", " + std::to_string(iy) +
                       "] lies outside the mesh of " + std::to_string(s.specimen.nx) + " x " +
                       std::to_string(s.specimen.ny) + " elements (0-based indices)");
}

YAML::Node parse_document(const std::string& text, const std::string& label) {
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(text);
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
