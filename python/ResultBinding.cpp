// csm.Evaluation: micro's VeResponse as numpy arrays and numbers (a copy: the arrays belong to
// the caller). Shapes: sigma, P, F (2, 2); A (2, 2, 2, 2) with A[i, j, k, l] = dP_ij/dF_kl,
// None when no tangent was asked.
#include "micro/VeResponse.hpp"
#include "python/Bindings.hpp"

#include <pybind11/numpy.h>

namespace csm::python {
namespace {

/// A row-major numpy copy of an Eigen matrix, in `shape` (the 4×4 tangent's rows are ij = 2i+j,
/// its columns kl = 2k+l, so row-major (2, 2, 2, 2) is A[i, j, k, l]).
template <class Matrix>
py::array_t<double> array_of(const Matrix& a, const std::vector<py::ssize_t>& shape) {
  py::array_t<double> out(shape);
  double* data = out.mutable_data();
  for (Eigen::Index r = 0; r < a.rows(); ++r)
    for (Eigen::Index c = 0; c < a.cols(); ++c) data[r * a.cols() + c] = a(r, c);
  return out;
}

const char* path_name(micro::SolverPath path) {
  switch (path) {
    case micro::SolverPath::implicit:
      return "implicit";
    case micro::SolverPath::fallback:
      return "fallback";
    default:
      return "dynamic";
  }
}

}  // namespace

void bind_results(py::module_& m) {
  using R = micro::VeResponse;
  py::class_<R>(m, "Evaluation",
                "One VE evaluation: stresses (Pa, tension positive), tangent and statistics")
      .def_property_readonly(
          "sigma",
          [](const R& r) {
            return array_of(r.cauchy, {2, 2});
          },
          "Cauchy stress, (2, 2)")
      .def_property_readonly(
          "P",
          [](const R& r) {
            return array_of(r.piola, {2, 2});
          },
          "first Piola-Kirchhoff stress, (2, 2)")
      .def_property_readonly(
          "A",
          [](const R& r) -> py::object {
            if (!r.has_tangent) return py::none();
            return array_of(r.tangent, {2, 2, 2, 2});
          },
          "A[i, j, k, l] = dP_ij/dF_kl, (2, 2, 2, 2); None without a tangent")
      .def_property_readonly(
          "F",
          [](const R& r) {
            return array_of(r.deformation_gradient, {2, 2});
          },
          "the deformation gradient reached, (2, 2)")
      .def_readonly("void_ratio", &R::void_ratio)
      .def_readonly("coordination", &R::coordination, "Z = 2 contacts / grains")
      .def_readonly("cohesive_coordination", &R::cohesive_coordination, "Zc = 2 bonds / grains")
      .def_readonly("broken_bonds", &R::broken_bonds, "bonds broken since bonding")
      .def_readonly("dem_steps", &R::dem_steps, "DEM steps of this evaluation")
      .def_readonly("implicit_iterations", &R::implicit_iterations)
      .def_readonly("unbalanced_force_ratio", &R::unbalanced_force_ratio)
      .def_readonly("largest_rupture_index", &R::largest_rupture_index)
      .def_readonly("converged", &R::converged)
      .def_readonly("failure", &R::failure, "why converged is False")
      .def_readonly("wall_s", &R::wall_s)
      .def_property_readonly("solver", [](const R& r) { return path_name(r.path); })
      .def("__repr__", [](const R& r) {
        return "<csm.Evaluation sigma11=" + std::to_string(r.cauchy(0, 0)) +
               " sigma22=" + std::to_string(r.cauchy(1, 1)) +
               (r.converged ? "" : " not converged: " + r.failure) + ">";
      });
}

}  // namespace csm::python
