#include "comm/output/FieldsWriter.hpp"

#include "comm/output/GpDerivedFields.hpp"

#include <cstdio>
#include <iostream>
#include <stdexcept>
#include <utility>
#include <vector>

namespace csm::output {
namespace {

std::string step_group_name(std::int64_t step) {
  char name[16];
  std::snprintf(name, sizeof name, "%06lld", static_cast<long long>(step));
  return name;
}

hsize_t rows(Eigen::Index n) { return static_cast<hsize_t>(n); }

void write_mesh(hid_t file, const MeshView& mesh) {
  h5::H5Id group(H5Gcreate2(file, "mesh", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                 "creation of /mesh");
  h5::write_doubles(group.get(), "nodes", mesh.nodes.data(), {rows(mesh.node_count()), 2});
  h5::write_int64s(group.get(), "elements", mesh.elements.data(), {rows(mesh.element_count()), 8});
  h5::write_doubles(group.get(), "gauss_points", mesh.gauss_points.data(),
                    {rows(mesh.gp_count()), 2});
  h5::write_attribute(group.get(), "nx", std::int64_t{mesh.nx});
  h5::write_attribute(group.get(), "ny", std::int64_t{mesh.ny});
}

void write_loading(hid_t file, const LoadingView& loading) {
  h5::H5Id group(H5Gcreate2(file, "loading", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                 "creation of /loading");
  h5::write_attribute(group.get(), "test", loading.test);
  h5::write_attribute(group.get(), "platen", loading.platen);
  h5::write_attribute(group.get(), "confining_pressure", loading.confining_pressure);
}

void write_scalars(hid_t group, const std::string& name, const GpScalars& values) {
  h5::write_doubles(group, name, values.data(), {rows(values.size())});
}

void write_step(hid_t group, const FieldSnapshot& s) {
  h5::write_attribute(group, "step", s.step);
  h5::write_attribute(group, "axial_strain", s.axial_strain);
  h5::write_attribute(group, "q", s.q);
  h5::write_attribute(group, "p", s.p);
  const hsize_t n_gp = rows(s.gp.current.rows());
  const GpDerivedFields derived = derive_gp_fields(s.gp);
  h5::write_doubles(group, "displacement", s.displacement.data(), {rows(s.displacement.rows()), 2});
  h5::write_doubles(group, "gp_coordinates", s.gp.current.data(), {n_gp, 2});
  h5::write_doubles(group, "F", derived.F.data(), {n_gp, 4});
  h5::write_doubles(group, "green_lagrange", derived.green_lagrange.data(), {n_gp, 3});
  write_scalars(group, "von_mises_strain", derived.von_mises_strain);
  h5::write_doubles(group, "cauchy", derived.cauchy.data(), {n_gp, 4});
  write_scalars(group, "void_ratio", s.gp.void_ratio);
  write_scalars(group, "coordination", s.gp.coordination);
  write_scalars(group, "cohesive_coordination", s.gp.cohesive_coordination);
  h5::write_int64s(group, "broken_bonds", s.gp.broken_bonds.data(), {n_gp});
  write_scalars(group, "ve_cost", s.gp.cost_s);
}

}  // namespace

FieldsWriter::FieldsWriter(std::filesystem::path path, MeshView mesh, FieldsFileMode mode,
                           std::int64_t resume_after, std::optional<LoadingView> loading)
    : path_(std::move(path)), mesh_(std::move(mesh)), loading_(std::move(loading)) {
  check_consistent(mesh_);
  const bool exists = std::filesystem::exists(path_);
  if (exists && mode == FieldsFileMode::create)
    throw std::runtime_error("fields file " + path_.string() +
                             " exists already; refusing to overwrite it (restart to append)");
  if (!exists) {
    create_file();
    return;
  }
  open_existing();
  if (resume_after >= 0) supersede_steps_after(resume_after);
}

void FieldsWriter::create_file() {
  // The 1.8 format, whose object headers carry checksums. Not 1.10's, though its chunk indexes
  // are smaller (a smoke run's file: 32 kB instead of 147 kB): its superblock marks a file open
  // for writing, and this file stays open through the run, so after a SIGKILL the restart
  // could not open it again ("file is already open for write"; the fault campaign found it).
  const h5::H5Id access(H5Pcreate(H5P_FILE_ACCESS), "file access properties");
  h5::check(H5Pset_libver_bounds(access.get(), H5F_LIBVER_V18, H5F_LIBVER_V18),
            "HDF5 1.8 file format");
  file_ = h5::H5Id(H5Fcreate(path_.c_str(), H5F_ACC_EXCL, H5P_DEFAULT, access.get()),
                   "creation of " + path_.string());
  h5::write_attribute(file_.get(), "format", std::string(kFormatName));
  h5::write_attribute(file_.get(), "version", kFormatVersion);
  write_mesh(file_.get(), mesh_);
  if (loading_) write_loading(file_.get(), *loading_);
  h5::H5Id steps(H5Gcreate2(file_.get(), "steps", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                 "creation of /steps");
  h5::check(H5Fflush(file_.get(), H5F_SCOPE_GLOBAL), "flush of " + path_.string());
}

void FieldsWriter::open_existing() {
  file_ = h5::H5Id(H5Fopen(path_.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), "open of " + path_.string());
  const std::string where = "fields file " + path_.string();
  if (!h5::has_link(file_.get(), "mesh") || !h5::has_link(file_.get(), "steps") ||
      h5::read_string_attribute(file_.get(), "format") != kFormatName)
    throw std::runtime_error(where + " is not a csm-fields file");
  const std::int64_t version = h5::read_int_attribute(file_.get(), "version");
  if (version != kFormatVersion && version != kUncheckedFormatVersion)
    throw std::runtime_error(where + " has format version " + std::to_string(version) +
                             "; this csm appends to " + std::to_string(kUncheckedFormatVersion) +
                             " and " + std::to_string(kFormatVersion));
  if (version == kUncheckedFormatVersion)
    std::cerr << "csm: warning: " << where
              << " has format version 1: its earlier steps carry no checksums\n";
  h5::H5Id group(H5Gopen2(file_.get(), "mesh", H5P_DEFAULT), "open of /mesh");
  if (h5::read_int_attribute(group.get(), "nx") != mesh_.nx ||
      h5::read_int_attribute(group.get(), "ny") != mesh_.ny)
    throw std::runtime_error(where + " holds another mesh (nx, ny differ); cannot append");
}

void FieldsWriter::supersede_steps_after(std::int64_t step) {
  h5::H5Id steps(H5Gopen2(file_.get(), "steps", H5P_DEFAULT), "open of /steps");
  std::vector<std::string> later;
  for (const std::string& name : h5::link_names(steps.get()))
    if (std::stoll(name) > step) later.push_back(name);
  if (later.empty()) return;
  if (!h5::has_link(file_.get(), "superseded"))
    h5::H5Id(H5Gcreate2(file_.get(), "superseded", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
             "creation of /superseded");
  std::string target = "superseded/after_" + step_group_name(step);
  for (int k = 1; h5::has_link(file_.get(), target); ++k)
    target = "superseded/after_" + step_group_name(step) + "_" + std::to_string(k);
  h5::H5Id group(H5Gcreate2(file_.get(), target.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                 "creation of /" + target);
  for (const std::string& name : later)
    h5::check(
        H5Lmove(steps.get(), name.c_str(), group.get(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT),
        "move of /steps/" + name + " to /" + target);
  h5::check(H5Fflush(file_.get(), H5F_SCOPE_GLOBAL), "flush of " + path_.string());
}

void FieldsWriter::write(const FieldSnapshot& snapshot) {
  check_consistent(mesh_, snapshot);
  h5::H5Id steps(H5Gopen2(file_.get(), "steps", H5P_DEFAULT), "open of /steps");
  const std::string name = step_group_name(snapshot.step);
  if (h5::has_link(steps.get(), name))
    throw std::runtime_error("fields file " + path_.string() + " already holds step " + name +
                             "; refusing to overwrite it");
  h5::H5Id group(H5Gcreate2(steps.get(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                 "creation of /steps/" + name);
  write_step(group.get(), snapshot);
  h5::check(H5Fflush(file_.get(), H5F_SCOPE_GLOBAL), "flush of " + path_.string());
}

}  // namespace csm::output
