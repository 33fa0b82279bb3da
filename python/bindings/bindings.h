// The parts of the extension module finwing._finwing, one per domain. Each
// converts Python values to the settings of one library call and its result
// back; the physics stays in the libraries.
#pragma once

#include <nanobind/nanobind.h>

#include <string>
#include <vector>

namespace finwing::python {

void BindModels(nanobind::module_& m);  // fish, ornithopter
void BindRuns(nanobind::module_& m);    // run, compare
void BindSweeps(nanobind::module_& m);  // sweep, tunnel
void BindLive(nanobind::module_& m);    // on the user's mujoco.MjData
void BindAttach(nanobind::module_& m);  // attach

// A row-major table as a 2-D float64 NumPy array that owns its data.
nanobind::object TableArray(std::vector<double> values, size_t columns);

}  // namespace finwing::python
