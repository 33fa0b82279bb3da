// finwing.attach: `finwing attach` on a model file, with the spec given as
// a TOML file or as a Python dict, converted here into the same TOML table
// the file would give (runner/attach/attach_spec.h). Given a path, the new
// MJCF is also written there as `finwing attach --out` writes it: whole or
// not at all (assets/output_file.h).
#include <nanobind/nanobind.h>
#include <nanobind/stl/string.h>

#include <toml++/toml.h>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>

#include "assets/output_file.h"
#include "plugins/config/config.h"
#include "python/bindings/bindings.h"
#include "runner/attach/attach.h"

namespace nb = nanobind;

namespace finwing::python {
namespace {

// The TOML node a Python value maps to: dict -> table, list/tuple -> array,
// bool, int, float, str.
using Node =
    std::variant<bool, int64_t, double, std::string, toml::table, toml::array>;

// `where` is the key path, for messages.
Node ToNode(nb::handle value, const std::string& where) {
  if (nb::isinstance<nb::bool_>(value)) return nb::cast<bool>(value);
  if (nb::isinstance<nb::int_>(value)) {
    // An int past int64 (10**30) is a number too: the spec's ranges refuse
    // it by key, where a cast would only say std::bad_cast.
    int64_t i = 0;
    if (nb::try_cast(value, i)) return i;
    const double d = PyFloat_AsDouble(value.ptr());
    if (d == -1.0 && PyErr_Occurred()) throw nb::python_error();
    return d;
  }
  if (nb::isinstance<nb::float_>(value)) return nb::cast<double>(value);
  if (nb::isinstance<nb::str>(value)) return nb::cast<std::string>(value);
  if (nb::isinstance<nb::dict>(value)) {
    toml::table table;
    for (auto [k, v] : nb::borrow<nb::dict>(value)) {
      const std::string key = nb::cast<std::string>(nb::str(k));
      std::visit([&](auto&& node) { table.insert(key, std::move(node)); },
                 ToNode(v, where + "." + key));
    }
    return table;
  }
  if (nb::isinstance<nb::list>(value) || nb::isinstance<nb::tuple>(value)) {
    toml::array array;
    for (nb::handle item : value) {
      std::visit([&](auto&& node) { array.push_back(std::move(node)); },
                 ToNode(item, where + "[]"));
    }
    return array;
  }
  throw ConfigError("finwing.attach: spec key '" + where +
                    "' has a value of type " +
                    nb::cast<std::string>(nb::str(value.type())) +
                    "; expected a dict, list, bool, int, float or str");
}

// The new MJCF, also written to `out` unless it is empty.
std::string AttachAndWrite(const std::string& model,
                           const attach::AttachSpec& spec,
                           const std::string& out) {
  std::optional<assets::OutputFile> file;
  if (!out.empty()) file.emplace(out, "out");  // an unwritable path fails now
  std::string xml = attach::Attach(model, spec).xml;
  if (file) file->WriteAndCommit(xml);
  return xml;
}

std::string AttachWithDict(const std::string& model, const nb::dict& spec,
                           const std::string& out) {
  const toml::table table = std::get<toml::table>(ToNode(spec, "spec"));
  const attach::AttachSpec parsed =
      attach::ParseAttachSpec(table, "finwing.attach spec");
  nb::gil_scoped_release unlocked;
  return AttachAndWrite(model, parsed, out);
}

std::string AttachWithFile(const std::string& model, const std::string& spec,
                           const std::string& out) {
  nb::gil_scoped_release unlocked;
  return AttachAndWrite(model, attach::ReadAttachSpec(spec), out);
}

}  // namespace

void BindAttach(nb::module_& m) {
  m.def("attach_dict", &AttachWithDict, nb::arg("model"), nb::arg("spec"),
        nb::arg("out"),
        "finwing attach on a model file with a spec dict: the new MJCF, also "
        "written to `out` unless it is empty.");
  m.def("attach_file", &AttachWithFile, nb::arg("model"), nb::arg("spec"),
        nb::arg("out"),
        "finwing attach on a model file with a TOML spec file: the new MJCF, "
        "also written to `out` unless it is empty.");
}

}  // namespace finwing::python
