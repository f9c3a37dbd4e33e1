// Writing a resolved scene back as YAML, and listing the schema's key paths; both walk the same
// declarations as the reader, so every key is written and every key is listed.
#include "config/SceneFile.hpp"
#include "config/SceneSchema.hpp"
#include "config/ShortestNumber.hpp"

#include <yaml-cpp/yaml.h>

#include <type_traits>

namespace csm::config {
namespace {

/// Emits each key of the schema with its value.
class Writer {
 public:
  explicit Writer(YAML::Emitter& out) : out_(out) {}

  template <class T>
  void operator()(std::string_view name, const T& field, const Range&, Presence) {
    out_ << YAML::Key << std::string(name) << YAML::Value;
    write(field);
  }

  template <class Params>
  void section(std::string_view name, Params& params) {
    out_ << YAML::Key << std::string(name) << YAML::Value << YAML::BeginMap;
    declare(*this, params);
    out_ << YAML::EndMap;
  }

 private:
  // Doubles go out as their shortest exact text, so a reload gives the same bits.
  void write(double x) { out_ << shortest_text(x); }
  void write(bool b) { out_ << YAML::TrueFalseBool << b; }
  void write(const std::string& s) { out_ << YAML::DoubleQuoted << s; }
  void write(const std::array<int, 2>& pair) {
    out_ << YAML::Flow << YAML::BeginSeq << pair[0] << pair[1] << YAML::EndSeq;
  }
  template <class T>
  void write(const T& value) {
    if constexpr (std::is_enum_v<T>)
      out_ << std::string(name_of(value));
    else
      out_ << value;
  }

  YAML::Emitter& out_;
};

/// Collects the full path of every key.
class PathLister {
 public:
  std::vector<std::string> paths;

  template <class T>
  void operator()(std::string_view name, T&, const Range&, Presence) {
    paths.push_back(prefix_ + std::string(name));
  }

  template <class Params>
  void section(std::string_view name, Params& params) {
    const std::string outer = prefix_;
    prefix_ += std::string(name) + ".";
    declare(*this, params);
    prefix_ = outer;
  }

 private:
  std::string prefix_;
};

}  // namespace

std::string to_yaml(const Scene& scene) {
  Scene copy = scene;
  YAML::Emitter out;
  out << YAML::BeginMap;
  Writer writer(out);
  declare(writer, copy);
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

std::vector<std::string> scene_key_paths() {
  Scene sample;
  PathLister lister;
  declare(lister, sample);
  return lister.paths;
}

}  // namespace csm::config
