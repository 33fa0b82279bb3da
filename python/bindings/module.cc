// finwing._finwing: the nanobind bindings under the Python package finwing
// (python/finwing). finwing's errors become Python exceptions carrying
// finwing's messages: bad input (ConfigError) a ValueError, a failed
// simulation or I/O a RuntimeError. A call that SIGINT or SIGTERM stopped
// (assets/interrupt.h) hands the signal on to Python's own handler: SIGINT
// raises KeyboardInterrupt with finwing's message.
#include <mujoco/mujoco.h>
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/string.h>

#include <csignal>
#include <memory>
#include <utility>

#include "assets/interrupt.h"
#include "plugins/config/config.h"
#include "plugins/host/registry.h"
#include "plugins/host/simulation.h"
#include "python/bindings/bindings.h"
#include "runner/output/provenance.h"
#include "runner/requests/requests.h"

namespace nb = nanobind;

namespace finwing::python {

nb::object TableArray(std::vector<double> values, size_t columns) {
  auto* owned = new std::vector<double>(std::move(values));
  nb::capsule owner(owned, [](void* p) noexcept {
    delete static_cast<std::vector<double>*>(p);
  });
  const size_t rows = columns == 0 ? 0 : owned->size() / columns;
  return nb::cast(nb::ndarray<nb::numpy, double, nb::ndim<2>>(
      owned->data(), {rows, columns}, owner));
}

namespace {

// Called once the call's InterruptScope has put Python's handlers back.
void HandOnSignal(const assets::Interrupted& e) {
  std::raise(e.signal());
  if (PyErr_CheckSignals() == 0) {
    // A handler that does not raise, or a thread other than the main one.
    PyErr_SetString(PyExc_RuntimeError, e.what());
  } else if (PyErr_ExceptionMatches(PyExc_KeyboardInterrupt)) {
    PyErr_Clear();
    PyErr_SetString(PyExc_KeyboardInterrupt, e.what());
  }
}

void TranslateErrors() {
  nb::register_exception_translator(
      [](const std::exception_ptr& p, void* /*payload*/) {
        try {
          std::rethrow_exception(p);
        } catch (const assets::Interrupted& e) {
          HandOnSignal(e);
        } catch (const ConfigError& e) {
          PyErr_SetString(PyExc_ValueError, e.what());
        } catch (const SimulationError& e) {
          PyErr_SetString(PyExc_RuntimeError, e.what());
        }
      });
}

}  // namespace
}  // namespace finwing::python

NB_MODULE(_finwing, m) {
  using namespace finwing;
  m.doc() = "finwing's C++ libraries; use the package finwing instead.";
  python::TranslateErrors();
  m.attr("MUJOCO_VERSION") = FINWING_MUJOCO_VERSION;
  m.def(
      "mujoco_loaded_version", [] { return std::string(mj_versionString()); },
      "The version of the libmujoco this process runs.");
  m.def("plugin_library", &PluginLibraryPath,
        "The absolute path of the plugin library libfinwing.so in use.");
  m.def(
      "plugin_name",
      [](int slot) {
        const mjpPlugin* plugin = mjp_getPluginAtSlot(slot);
        return std::string(plugin ? plugin->name : "");
      },
      nb::arg("slot"), "The name of the MuJoCo plugin registered at `slot`.");
  m.def(
      "provenance", [] { return output::Provenance().dump(); },
      "finwing's provenance record (version, commit, MuJoCo) as JSON.");
  m.def(
      "request_keys",
      [](const std::string& name) {
        return requests::KeysJson(requests::RequestKeysOf(name)).dump();
      },
      nb::arg("name"), "The keys of a request (`finwing keys NAME --json`).");
  python::BindModels(m);
  python::BindRuns(m);
  python::BindSweeps(m);
  python::BindLive(m);
  python::BindAttach(m);
}
