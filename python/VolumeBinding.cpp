// csm.VolumeElement: a Gauss point's micro::VolumePoint (committed VE, trial, settings), driven
// by micro/ and comm/app/VeDriver exactly as a run's Gauss point and csm ve drive it. The GIL
// is released while a VE computes, so threads may drive different VEs at once; calls on one VE
// wait for each other.
#include "comm/app/SceneModels.hpp"
#include "comm/app/VeDriver.hpp"
#include "python/Bindings.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <memory>
#include <mutex>
#include <string>

namespace csm::python {
namespace {

using namespace pybind11::literals;

/// A VE of the module: its point, whether its last evaluation may be committed, and the lock
/// of the calls that use it.
struct VolumeHandle {
  micro::VolumePoint point;
  bool has_trial = false;
  bool trial_converged = false;
  std::unique_ptr<std::mutex> busy = std::make_unique<std::mutex>();
  /// The rupture passes of drive()'s rows when the point holds its bonds: the scene's
  /// solver.max_rupture_passes, or the default one for a VE loaded without a scene.
  int max_rupture_passes = config::SolverParams{}.max_rupture_passes;
};

/// ve.csv's columns, the row layout drive() returns (python/csm/volume.py names them).
constexpr int kRowColumns = 15;

VolumeHandle copy_of(const VolumeHandle& v) {
  const std::lock_guard lock(*v.busy);
  VolumeHandle copy{v.point, v.has_trial, v.trial_converged};
  copy.max_rupture_passes = v.max_rupture_passes;
  return copy;
}

VolumeHandle load(const std::filesystem::path& path, std::size_t gp, const LoadedScene* scene) {
  micro::VolumePoint p = app::point_from_file(path.string(), gp, "VolumeElement.load");
  if (!scene) return {std::move(p)};
  VolumeHandle v{micro::VolumePoint(p.committed(), p.contact(),
                                    app::dynamics_settings(scene->scene),
                                    app::tangent_settings(scene->scene))};
  v.max_rupture_passes = scene->scene.solver.max_rupture_passes;
  return v;
}

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// A finite 2 x 2 tensor from an array; `name` and `unit` go into the error.
Eigen::Matrix2d tensor2(const Array& a, const char* name, const char* unit) {
  if (a.ndim() != 2 || a.shape(0) != 2 || a.shape(1) != 2)
    throw py::value_error(std::string(name) + ": expected a 2 x 2 array (" + name +
                          "[i, j] = " + name + "_ij" + unit + ")");
  Eigen::Matrix2d out;
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) out(i, j) = a.at(i, j);
  if (!out.allFinite())
    throw py::value_error(std::string(name) + ": every component must be finite");
  return out;
}

Eigen::Matrix2d deformation_gradient(const Array& F) {
  const Eigen::Matrix2d out = tensor2(F, "F", "");
  if (out.determinant() <= 0.0) throw py::value_error("F: det F must be positive");
  return out;
}

Eigen::Matrix2d velocity_gradient(const Array& L) { return tensor2(L, "L", ", 1/s"); }

micro::VeResponse evaluate(VolumeHandle& v, const Eigen::Matrix2d& F, bool tangent) {
  const py::gil_scoped_release release;
  const std::lock_guard lock(*v.busy);
  micro::VeResponse r = v.point.evaluate(F, tangent);
  v.has_trial = true;
  v.trial_converged = r.converged;
  return r;
}

micro::VeResponse advance(VolumeHandle& v, const Eigen::Matrix2d& L, double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) throw py::value_error("dt: must be a finite time > 0");
  const py::gil_scoped_release release;
  const std::lock_guard lock(*v.busy);
  micro::VeResponse r = v.point.advance(L, dt);
  v.has_trial = false;
  return r;
}

void commit(VolumeHandle& v) {
  const std::lock_guard lock(*v.busy);
  if (!v.has_trial)
    throw py::value_error("commit: no evaluation since the last commit or rollback");
  if (!v.trial_converged)
    throw py::value_error("commit: the last evaluation did not converge; roll back instead");
  v.point.commit();
  v.has_trial = false;
}

void rollback(VolumeHandle& v) {
  const std::lock_guard lock(*v.busy);
  v.point.rollback();
  v.has_trial = false;
}

/// One ve.csv row, as csm ve writes it (VeCommand.cpp), in doubles.
void put_row(double* row, std::size_t step, const micro::VeResponse& r) {
  const Eigen::Matrix2d& F = r.deformation_gradient;
  const Eigen::Matrix2d& s = r.cauchy;
  const double values[kRowColumns] = {static_cast<double>(step),
                                      F(0, 0),
                                      F(0, 1),
                                      F(1, 0),
                                      F(1, 1),
                                      s(0, 0),
                                      s(0, 1),
                                      s(1, 0),
                                      s(1, 1),
                                      r.void_ratio,
                                      r.coordination,
                                      r.cohesive_coordination,
                                      static_cast<double>(r.broken_bonds),
                                      static_cast<double>(r.dem_steps),
                                      r.converged ? 1.0 : 0.0};
  std::copy(values, values + kRowColumns, row);
}

/// Drives the committed VE along PATH.csv text, committing its end when every row converged.
/// Returns (rows, tangents or None, failure or None).
py::tuple drive(VolumeHandle& v, const std::string& text, const std::string& source, bool tangent) {
  const std::vector<micro::PathRow> rows = app::read_path_text(text, source);
  std::vector<double> values;
  std::vector<double> tangents;
  app::DriveOutcome outcome;
  {
    const py::gil_scoped_release release;
    const std::lock_guard lock(*v.busy);
    app::DrivenVolume driven{v.point.committed(), v.point.contact()};
    outcome = app::drive_rows(driven, rows, v.point.dynamics(), v.max_rupture_passes,
                              v.point.tangent_settings(), tangent,
                              [&](std::size_t step, const app::DrivenRow& row) {
                                values.resize(values.size() + kRowColumns);
                                put_row(&values[values.size() - kRowColumns], step, row.response);
                                const double* a = row.tangent.data();  // column-major
                                for (int ij = 0; ij < 4; ++ij)
                                  for (int kl = 0; kl < 4; ++kl)
                                    tangents.push_back(row.has_tangent ? a[kl * 4 + ij] : NAN);
                              });
    if (!outcome.failed) {
      v.point = micro::VolumePoint(std::move(driven.ve), v.point.contact(), v.point.dynamics(),
                                   v.point.tangent_settings());
      v.has_trial = false;
    }
  }
  const auto n = static_cast<py::ssize_t>(outcome.rows);
  py::array_t<double> table({n, py::ssize_t{kRowColumns}});
  std::copy(values.begin(), values.end(), table.mutable_data());
  py::object a = py::none();
  if (tangent) {
    py::array_t<double> all({n, py::ssize_t{2}, py::ssize_t{2}, py::ssize_t{2}, py::ssize_t{2}});
    std::copy(tangents.begin(), tangents.end(), all.mutable_data());
    a = all;
  }
  return py::make_tuple(table, a,
                        outcome.failed ? py::object(py::str(outcome.failure)) : py::none());
}

}  // namespace

py::object prepare_volume(const LoadedScene& loaded, std::optional<std::int64_t> seed) {
  config::Scene scene = loaded.scene;
  if (seed) scene.grains.seed = *seed;
  std::unique_ptr<VolumeHandle> v;
  {
    const py::gil_scoped_release release;  // a preparation takes seconds
    app::DrivenVolume d = app::volume_from_scene(scene);
    v = std::make_unique<VolumeHandle>(VolumeHandle{micro::VolumePoint(
        std::move(d.ve), d.contact, app::dynamics_settings(scene), app::tangent_settings(scene))});
    v->max_rupture_passes = scene.solver.max_rupture_passes;
  }
  return py::cast(std::move(v));
}

void bind_volume(py::module_& m) {
  py::class_<VolumeHandle>(m, "VolumeElement",
                           "A DEM volume element with its committed state and last trial")
      .def_static("load", &load, "path"_a, "gp"_a = 0, "scene"_a = nullptr,
                  "VE state gp of a csm prepare file or a checkpoint; with scene, driven with "
                  "its dem and tangent settings (as a restart), else with those stored")
      .def(
          "evaluate",
          [](VolumeHandle& v, const Array& F, bool tangent) {
            return evaluate(v, deformation_gradient(F), tangent);
          },
          "F"_a, "tangent"_a = true,
          "The trial response at F (total, from the reference cell), from the committed state")
      .def(
          "advance",
          [](VolumeHandle& v, const Array& L, double dt) {
            return advance(v, velocity_gradient(L), dt);
          },
          "L"_a, "dt"_a,
          "The explicit scheme's step: the committed VE itself moves under the velocity "
          "gradient L for dt seconds, in equal DEM steps within its stable step (no trial)")
      .def("commit", &commit, "Adopt the last (converged) trial")
      .def("rollback", &rollback, "Forget the trial (and the step's ruptures)")
      .def(
          "break_overloaded_bonds",
          [](VolumeHandle& v) {
            const std::lock_guard lock(*v.busy);
            return v.point.break_overloaded_bonds();
          },
          "The rupture pass of a run: marks the bonds with zeta > 1 at the last trial")
      .def("_drive", &drive, "text"_a, "source"_a, "tangent"_a)
      .def("copy", &copy_of)
      .def("__copy__", &copy_of)
      .def("__deepcopy__", [](const VolumeHandle& v, const py::dict&) { return copy_of(v); })
      .def_property_readonly(
          "grains", [](const VolumeHandle& v) { return v.point.committed().grain_count(); })
      .def_property_readonly(
          "bonds", [](const VolumeHandle& v) { return v.point.committed().bonded_count(); })
      .def_property_readonly("void_ratio",
                             [](const VolumeHandle& v) { return v.point.committed().void_ratio(); })
      .def_property_readonly("broken_bonds",
                             [](const VolumeHandle& v) { return v.point.committed().broken_bonds; })
      .def_property_readonly(
          "F",
          [](const VolumeHandle& v) {
            const Eigen::Matrix2d F = v.point.committed().deformation_gradient();
            py::array_t<double> out({2, 2});
            for (int i = 0; i < 2; ++i)
              for (int j = 0; j < 2; ++j) out.mutable_at(i, j) = F(i, j);
            return out;
          },
          "the committed deformation gradient, (2, 2)")
      .def("__repr__", [](const VolumeHandle& v) {
        return "<csm.VolumeElement " + std::to_string(v.point.committed().grain_count()) +
               " grains, " + std::to_string(v.point.committed().bonded_count()) + " bonds>";
      });
}

}  // namespace csm::python
