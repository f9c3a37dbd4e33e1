#include "comm/app/OutputFolder.hpp"

#include <regex>
#include <string>
#include <vector>

namespace csm::app {
namespace {

namespace fs = std::filesystem;

/// The first `stem-N` + `suffix` in `dir` that does not exist yet.
fs::path first_free(const fs::path& dir, const std::string& stem, const std::string& suffix) {
  for (int n = 1;; ++n) {
    fs::path candidate = dir / (stem + "-" + std::to_string(n) + suffix);
    if (!fs::exists(candidate)) return candidate;
  }
}

}  // namespace

void prepare_output_folder(const fs::path& dir, int restart_step) {
  fs::create_directories(dir);
  if (restart_step < 0) return;
  if (fs::exists(dir / "curve.csv"))
    fs::rename(dir / "curve.csv", first_free(dir, "curve.before-restart", ".csv"));
  const std::regex checkpoint_name(R"(checkpoint_(\d+)\.h5)");
  std::vector<fs::path> later;
  for (const fs::directory_entry& entry : fs::directory_iterator(dir)) {
    std::smatch m;
    const std::string name = entry.path().filename().string();
    if (std::regex_match(name, m, checkpoint_name) && std::stoi(m[1]) > restart_step)
      later.push_back(entry.path());
  }
  if (later.empty()) return;
  const fs::path aside = first_free(dir, "superseded", "");
  fs::create_directory(aside);
  for (const fs::path& file : later) fs::rename(file, aside / file.filename());
}

}  // namespace csm::app
