// python/src/common.hpp — conversions shared by the binding files of the irme Python module.
// The module binds the C++ library thinly: values in, values out; no numerics here.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "irme/identify/fit_statistics.hpp"
#include "irme/simulate/run_project.hpp"

namespace irme::python {

namespace py = pybind11;

// A Python value (None, bool, int, float, str, os.PathLike, dict, list, tuple, NumPy scalars and
// arrays) as JSON; raises ValueError for anything else (naming `where`).
nlohmann::json to_json(py::handle value, const std::string& where = "");
// JSON as plain Python values (dict, list, str, float, int, bool, None).
py::object from_json(const nlohmann::json& value);
py::object from_json(const nlohmann::ordered_json& value);
// A table as a dict {column name: NumPy float array or list of str}, in column order.
py::dict table_to_dict(const simulate::Table& table);
// A std::vector<double> as a 1-D NumPy array (copied).
py::array_t<double> to_array(const std::vector<double>& v);
// The statistics of a fit of the shared fitting layer (parameter_names, parameters,
// standard_errors, covariance, n, p, ssr, rmse, residual_standard_error, r2, ...).
py::dict statistics(const identify::FitStatistics& s);

void bind_response(py::module_& m);
void bind_materials(py::module_& m);
void bind_identify(py::module_& m);
void bind_simulate(py::module_& m);
void bind_report(py::module_& m);

}  // namespace irme::python
