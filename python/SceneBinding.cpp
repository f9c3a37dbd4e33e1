// csm.Scene: a scene loaded, overridden and validated by config/ (the loader of the command
// line; overrides are its --set arguments), readable as a nested dict or by key path.
#include "config/SceneFile.hpp"
#include "config/SceneOverrides.hpp"
#include "config/SceneSchema.hpp"
#include "python/Bindings.hpp"

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <algorithm>
#include <type_traits>

namespace csm::python {
namespace {

using namespace pybind11::literals;

/// Fills a nested dict with the scene's keys, walking the schema as the YAML writer does.
class DictWriter {
 public:
  explicit DictWriter(py::dict& out) : out_(out) {}

  template <class T>
  void operator()(std::string_view name, const T& field, const config::Range&, config::Presence) {
    if constexpr (std::is_enum_v<T>)
      out_[py::str(std::string(name))] = std::string(config::name_of(field));
    else
      out_[py::str(std::string(name))] = py::cast(field);
  }

  template <class Params>
  void section(std::string_view name, Params& params) {
    py::dict inner;
    DictWriter writer(inner);
    config::declare(writer, params);
    out_[py::str(std::string(name))] = inner;
  }

 private:
  py::dict& out_;
};

py::dict as_dict(const LoadedScene& loaded) {
  config::Scene copy = loaded.scene;
  py::dict out;
  DictWriter writer(out);
  config::declare(writer, copy);
  return out;
}

/// A Python value as the YAML text of an override: bools as true/false, sequences as flow
/// lists, numbers by repr (the shortest text that reads back to the same double).
std::string yaml_text(const py::handle& value) {
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    std::string text = "[";
    for (const py::handle& item : value) text += (text.size() > 1 ? ", " : "") + yaml_text(item);
    return text + "]";
  }
  return py::repr(value).cast<std::string>();
}

/// `overrides` merged into `base`: a key given again takes its new value, in its old place.
std::vector<std::pair<std::string, std::string>> merged(
    std::vector<std::pair<std::string, std::string>> base, const py::dict& overrides) {
  for (const auto& [key, value] : overrides) {
    const auto name = py::str(key).cast<std::string>();
    const std::string text = yaml_text(value);
    auto found =
        std::find_if(base.begin(), base.end(), [&](const auto& o) { return o.first == name; });
    if (found == base.end())
      base.emplace_back(name, text);
    else
      found->second = text;
  }
  return base;
}

/// Messages name the file as given; the scene keeps its absolute path, so that with_overrides
/// and mpirun find it from any working folder.
LoadedScene load_file(const std::filesystem::path& path, const py::dict& overrides) {
  LoadedScene loaded{{}, "", merged({}, overrides)};
  loaded.scene = config::load_scene_file(path.string(), set_arguments(loaded));
  loaded.path = std::filesystem::absolute(path).lexically_normal().string();
  return loaded;
}

LoadedScene load_text(const std::string& text, const py::dict& overrides) {
  LoadedScene loaded{{}, "", merged({}, overrides)};
  loaded.scene = config::load_scene_text(text, set_arguments(loaded));
  return loaded;
}

/// The value at `key` (a key path such as contact.friction, or a section); KeyError otherwise.
py::object item(const LoadedScene& loaded, const std::string& key) {
  py::object node = as_dict(loaded);
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = key.find('.', start);
    const std::string part = key.substr(start, dot == std::string::npos ? dot : dot - start);
    if (!py::isinstance<py::dict>(node) || !node.cast<py::dict>().contains(part)) {
      const std::string hint = config::closest_key(key, config::scene_key_paths());
      throw py::key_error(key + ": unknown key" +
                          (hint.empty() ? "" : "; did you mean " + hint + "?"));
    }
    node = node[py::str(part)];
    if (dot == std::string::npos) return node;
    start = dot + 1;
  }
}

}  // namespace

std::vector<std::string> set_arguments(const LoadedScene& loaded) {
  std::vector<std::string> out;
  for (const auto& [key, value] : loaded.overrides) out.push_back(key + "=" + value);
  return out;
}

void bind_scene(py::module_& m) {
  py::class_<LoadedScene>(m, "Scene", "A resolved, validated scene (config/'s loader)")
      .def_static("load", &load_file, "path"_a, "overrides"_a = py::dict(),
                  "Loads a scene file with overrides {key.path: value}, as csm's --set")
      .def_static("from_yaml", &load_text, "text"_a, "overrides"_a = py::dict(),
                  "Loads a scene from YAML text")
      .def(
          "with_overrides",
          [](const LoadedScene& s, const py::dict& overrides) {
            LoadedScene out{{}, s.path, merged(s.overrides, overrides)};
            out.scene = s.path.empty()
                            ? config::load_scene_text(config::to_yaml(s.scene), set_arguments(out))
                            : config::load_scene_file(s.path, set_arguments(out));
            return out;
          },
          "overrides"_a, "The same scene with more (or changed) overrides")
      .def("__getitem__", &item, "key"_a)
      .def("__contains__",
           [](const LoadedScene& /*scene*/, const std::string& key) {
             const auto keys = config::scene_key_paths();
             return std::find(keys.begin(), keys.end(), key) != keys.end();
           })
      .def("to_dict", &as_dict, "Every key, defaults filled, as nested dicts")
      .def(
          "keys", [](const LoadedScene&) { return config::scene_key_paths(); },
          "Every key path, in file order")
      .def("to_yaml", [](const LoadedScene& s) { return config::to_yaml(s.scene); })
      .def_property_readonly("name", [](const LoadedScene& s) { return s.scene.name; })
      .def_property_readonly("path", [](const LoadedScene& s) { return s.path; })
      .def_property_readonly("overrides",
                             [](const LoadedScene& s) {
                               py::dict out;
                               for (const auto& [k, v] : s.overrides) out[py::str(k)] = v;
                               return out;
                             })
      .def("prepare_ve", &prepare_volume, "seed"_a = py::none(),
           "The scene's VE at loading.confining_pressure, as csm ve and a run's Gauss points "
           "start (seed replaces grains.seed)")
      .def("__repr__", [](const LoadedScene& s) {
        return "<csm.Scene '" + s.scene.name + "'" + (s.path.empty() ? "" : " from " + s.path) +
               ", " + std::to_string(s.overrides.size()) + " override(s)>";
      });
}

}  // namespace csm::python
