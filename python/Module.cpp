// _csm: the extension of the Python package csm (python/csm/__init__.py re-exports it). MPI is
// initialised at import, as csm's main does (the checkpoint reader and the run need it), and
// finalised at the interpreter's exit unless someone else (mpi4py) initialised it.
#include "python/Bindings.hpp"

#include <mpi.h>

namespace {

void initialise_mpi(pybind11::module_& m) {
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (initialised) return;
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  pybind11::module_::import("atexit").attr("register")(pybind11::cpp_function([] {
    int finalised = 0;
    MPI_Finalized(&finalised);
    if (!finalised) MPI_Finalize();
  }));
  m.attr("mpi_initialised_here") = true;
}

}  // namespace

PYBIND11_MODULE(_csm, m) {
  m.doc() = "csm's scenes, volume elements and runs (the extension of the package csm)";
  m.attr("mpi_initialised_here") = false;
  initialise_mpi(m);
  csm::python::bind_errors(m);
  csm::python::bind_scene(m);
  csm::python::bind_results(m);
  csm::python::bind_volume(m);
  csm::python::bind_run(m);
}
