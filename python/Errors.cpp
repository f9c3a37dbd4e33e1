// The module's exceptions: a rejected scene (SceneError, naming the key), an input of a VE or a
// run that cannot be used (InputError: a file, a cache, an existing output), and a run that
// started but did not finish (RunError). csm's own exception types are translated here, once.
#include "comm/Checkpoint.hpp"
#include "comm/app/SceneVolumes.hpp"
#include "comm/app/VeDriver.hpp"
#include "config/SceneError.hpp"
#include "python/Bindings.hpp"

namespace csm::python {

void bind_errors(py::module_& m) {
  // Python owns these type objects for the module's lifetime (pybind11's pattern for exceptions).
  static py::exception<config::SceneError> scene_error(m, "SceneError", PyExc_ValueError);
  static py::exception<app::VeInputError> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<std::runtime_error> run_error(m, "RunError", PyExc_RuntimeError);
  scene_error.doc() =
      "A rejected scene or override: .key (the key path), .source (file or override), .line "
      "(1-based, 0 when unknown), .detail (what is wrong)";
  input_error.doc() = "An input file, cache or output folder that cannot be used";
  run_error.doc() = "A run or a drive that started but did not finish";
  // By value: pybind11's translator type is void (*)(std::exception_ptr).
  py::register_exception_translator([](std::exception_ptr p) {  // NOLINT(performance-*)
    try {
      if (p) std::rethrow_exception(p);
    } catch (const config::SceneError& e) {
      // An instance, so that it carries the key: py::exception's call would only set the text.
      py::object error = py::reinterpret_borrow<py::object>(scene_error.ptr())(e.what());
      error.attr("key") = e.key();
      error.attr("source") = e.source();
      error.attr("line") = e.line();
      error.attr("detail") = e.detail();
      PyErr_SetObject(scene_error.ptr(), error.ptr());
    } catch (const app::VeInputError& e) {
      input_error(e.what());
    } catch (const app::CacheMismatch& e) {
      input_error(e.what());
    } catch (const comm::CheckpointError& e) {
      input_error(e.what());
    }
  });
}

}  // namespace csm::python
