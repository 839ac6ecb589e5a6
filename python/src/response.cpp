// python/src/response.cpp — layered elastic responses (irme/response) for Python.
#include <chrono>
#include <mutex>
#include <stdexcept>

#include "common.hpp"
#include "irme/core/error.hpp"
#include "irme/response/layered_elastic.hpp"
#include "irme/response/respond_io.hpp"

namespace irme::python {
namespace {

namespace r = irme::response;

// Points as JSON objects for the respond reader: a list of dicts as given, or an (n, 3) / (n, 4)
// array of x, y, z [, layer] (layer 0 = not given).
nlohmann::json points_json(py::handle points) {
  const bool list_of_rows = (py::isinstance<py::list>(points) || py::isinstance<py::tuple>(points)) &&
                            py::len(points) > 0 && !py::isinstance<py::dict>(points[py::int_(0)]);
  if (!list_of_rows && !py::isinstance<py::array>(points) && !py::hasattr(points, "__array__"))
    return to_json(points, "/points");
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(points);
  if (!a) throw InputError("/points", "expected a list of point objects or an (n, 3) / (n, 4) array");
  if (a.ndim() != 2 || (a.shape(1) != 3 && a.shape(1) != 4))
    throw InputError("/points", "an array of points must have shape (n, 3) (x, y, z) or (n, 4) (x, y, z, layer), got " +
                                    py::repr(py::tuple(py::cast(std::vector<py::ssize_t>(a.shape(), a.shape() + a.ndim())))).cast<std::string>());
  nlohmann::json j = nlohmann::json::array();
  auto v = a.unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i) {
    nlohmann::json p = {{"x", v(i, 0)}, {"y", v(i, 1)}, {"z", v(i, 2)}};
    if (a.shape(1) == 4 && v(i, 3) != 0.0) {
      const double L = v(i, 3);
      if (L == static_cast<double>(static_cast<long long>(L))) {
        p["layer"] = static_cast<long long>(L);
      } else {
        p["layer"] = L;  // the reader says it is not a whole number
      }
    }
    j.push_back(std::move(p));
  }
  return j;
}

// One case from Python: a respond-format dict {"layers", "loads", "points"} or the three parts.
r::RespondCase make_case(py::handle layers_or_case, py::handle loads, py::handle points) {
  nlohmann::json j;
  if (py::isinstance<py::dict>(layers_or_case) && loads.is_none() && points.is_none()) {
    py::dict d = layers_or_case.cast<py::dict>();
    j = nlohmann::json::object();
    for (auto item : d) {
      const auto key = py::str(item.first).cast<std::string>();
      j[key] = key == "points" ? points_json(item.second) : to_json(item.second, "/" + key);
    }
  } else {
    j = {{"layers", to_json(layers_or_case, "/layers")}, {"loads", to_json(loads, "/loads")},
         {"points", points_json(points)}};
  }
  return r::parse_respond_case(j, "");
}

struct Responses {
  py::array_t<double> displacement_m, stress_Pa, strain, principal_stress_Pa, principal_strain;
  py::array_t<int> layer;
};

Responses to_python(const std::vector<r::PointResponse>& res) {
  const auto n = static_cast<py::ssize_t>(res.size());
  Responses o{py::array_t<double>({n, py::ssize_t(3)}), py::array_t<double>({n, py::ssize_t(6)}),
              py::array_t<double>({n, py::ssize_t(6)}), py::array_t<double>({n, py::ssize_t(3)}),
              py::array_t<double>({n, py::ssize_t(3)}), py::array_t<int>(n)};
  double* u = o.displacement_m.mutable_data();
  double* s = o.stress_Pa.mutable_data();
  double* e = o.strain.mutable_data();
  double* ps = o.principal_stress_Pa.mutable_data();
  double* pe = o.principal_strain.mutable_data();
  int* L = o.layer.mutable_data();
  for (std::size_t i = 0; i < res.size(); ++i) {
    const auto& p = res[i];
    for (int k = 0; k < 3; ++k) {
      u[3 * i + k] = p.displacement_m[k];
      ps[3 * i + k] = p.principal_stress_Pa[k];
      pe[3 * i + k] = p.principal_strain[k];
    }
    const r::SymmetricTensor* t[2] = {&p.stress_Pa, &p.strain};
    double* out[2] = {s + 6 * i, e + 6 * i};
    for (int q = 0; q < 2; ++q) {
      out[q][0] = t[q]->xx, out[q][1] = t[q]->yy, out[q][2] = t[q]->zz;
      out[q][3] = t[q]->xy, out[q][4] = t[q]->xz, out[q][5] = t[q]->yz;
    }
    L[i] = p.layer;
  }
  return o;
}

r::SolverOptions solver_options(double relative_tolerance) {
  r::SolverOptions o;
  if (!(relative_tolerance > 0.0 && relative_tolerance < 1.0))
    throw InputError("relative_tolerance", "must be in (0, 1), got " + std::to_string(relative_tolerance));
  o.relative_tolerance = relative_tolerance;
  return o;
}

Responses solve_case(const r::RespondCase& c, double tolerance) {
  const auto o = solver_options(tolerance);
  std::vector<r::PointResponse> res;
  {
    py::gil_scoped_release release;
    res = r::solve_respond_case(c, o);
  }
  return to_python(res);
}

// A ResponseModel with the case it was built from (the thicknesses stay, moduli may change).
// The C++ model reuses scratch buffers, so concurrent solves (threads, with the GIL released)
// are serialised by `mutex` instead of racing.
struct Model {
  r::RespondCase c;
  r::ResponseModel model;
  mutable std::mutex mutex;
  Model(r::RespondCase cs, double tolerance)
      : c(std::move(cs)), model(c.structure, c.loads, c.points, solver_options(tolerance)) {}
};

r::Structure with_properties(const r::Structure& base, const std::string& where, py::object moduli, py::object poisson) {
  r::Structure s = base;
  const std::size_t n = s.layers.size();
  auto fill = [&](py::object values, const char* name, auto set) {
    if (values.is_none()) return;
    auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(values);
    if (!a || a.ndim() != 1 || static_cast<std::size_t>(a.shape(0)) != n)
      throw InputError(name, "expected " + std::to_string(n) + " values, one per layer");
    for (std::size_t i = 0; i < n; ++i) set(s.layers[i], a.at(static_cast<py::ssize_t>(i)));
  };
  fill(moduli, "moduli_Pa", [](r::Layer& L, double v) { L.modulus_Pa = v; });
  fill(poisson, "poisson", [](r::Layer& L, double v) { L.poisson = v; });
  // The respond reader's checks (the modulus range, ν, the moduli's ratio), not only the engine's.
  r::validate_respond_structure(s, where);
  return s;
}

}  // namespace

void bind_response(py::module_& m) {
  m.attr("TENSOR_COMPONENTS") = py::make_tuple("xx", "yy", "zz", "xy", "xz", "yz");

  py::class_<Responses>(m, "Responses",
                        "Layered elastic responses at n points (SI; tension positive, z down; tensor shear "
                        "strains; principal values ascending; tensor columns xx, yy, zz, xy, xz, yz).")
      .def_readonly("displacement_m", &Responses::displacement_m, "(n, 3) x, y, z; z positive down")
      .def_readonly("stress_Pa", &Responses::stress_Pa, "(n, 6) xx, yy, zz, xy, xz, yz")
      .def_readonly("strain", &Responses::strain, "(n, 6) xx, yy, zz, xy, xz, yz (tensor components)")
      .def_readonly("principal_stress_Pa", &Responses::principal_stress_Pa, "(n, 3) ascending")
      .def_readonly("principal_strain", &Responses::principal_strain, "(n, 3) ascending")
      .def_readonly("layer", &Responses::layer, "(n,) 1-based layer whose material was used")
      .def("__len__", [](const Responses& r) { return r.layer.shape(0); })
      .def("__repr__", [](const Responses& r) { return "<irme.Responses at " + std::to_string(r.layer.shape(0)) + " points>"; });

  py::class_<r::RespondCase>(m, "Case",
                             "A structure, loads and points, read by the `irme respond` reader (numbers in SI "
                             "or strings with units, docs/respond-format.md). Bad input raises ValueError "
                             "naming the field, as the CLI does.")
      .def(py::init([](py::object layers, py::object loads, py::object points) {
             return make_case(layers, loads, points);
           }),
           py::arg("layers"), py::arg("loads") = py::none(), py::arg("points") = py::none(),
           "Case(layers, loads, points) or Case({'layers': ..., 'loads': ..., 'points': ...}); points may be an "
           "(n, 3) or (n, 4) array of x, y, z [, layer] in m")
      .def_property_readonly("n_layers", [](const r::RespondCase& c) { return c.structure.layers.size(); })
      .def_property_readonly("n_points", [](const r::RespondCase& c) { return c.points.size(); })
      .def_property_readonly("n_loads", [](const r::RespondCase& c) { return c.loads.size(); })
      .def_property_readonly("thicknesses_m", [](const r::RespondCase& c) {
        std::vector<double> v;
        for (const auto& L : c.structure.layers) v.push_back(L.thickness_m);
        return to_array(v);
      })
      .def_property_readonly("moduli_Pa", [](const r::RespondCase& c) {
        std::vector<double> v;
        for (const auto& L : c.structure.layers) v.push_back(L.modulus_Pa);
        return to_array(v);
      })
      .def_property_readonly("poisson", [](const r::RespondCase& c) {
        std::vector<double> v;
        for (const auto& L : c.structure.layers) v.push_back(L.poisson);
        return to_array(v);
      })
      .def("__repr__", [](const r::RespondCase& c) {
        return "<irme.Case " + std::to_string(c.structure.layers.size()) + " layers, " + std::to_string(c.loads.size()) +
               " loads, " + std::to_string(c.points.size()) + " points>";
      });

  m.def("respond",
        [](py::object layers_or_case, py::object loads, py::object points, double relative_tolerance) -> py::object {
          if (py::isinstance<r::RespondCase>(layers_or_case) && loads.is_none() && points.is_none())
            return py::cast(solve_case(layers_or_case.cast<const r::RespondCase&>(), relative_tolerance));
          if (py::isinstance<py::dict>(layers_or_case) && loads.is_none() && points.is_none() &&
              layers_or_case.cast<py::dict>().contains("cases")) {
            // A batch {"cases": [...]}: read by the CLI's reader (errors name /cases/<i>/...).
            const auto input = r::parse_respond_input(to_json(layers_or_case, ""));
            const auto o = solver_options(relative_tolerance);
            std::vector<std::vector<r::PointResponse>> res;
            {
              py::gil_scoped_release release;
              res = r::solve_respond_input(input, o);
            }
            py::list out;
            for (const auto& one : res) out.append(py::cast(to_python(one)));
            return out;
          }
          return py::cast(solve_case(make_case(layers_or_case, loads, points), relative_tolerance));
        },
        py::arg("case_or_layers"), py::arg("loads") = py::none(), py::arg("points") = py::none(), py::kw_only(),
        py::arg("relative_tolerance") = 1e-8,
        "respond(case) or respond(layers, loads, points) -> Responses. One-shot layered elastic solve "
        "(irme::response::solve); `case` is an irme.Case or a respond-format dict; a batch dict "
        "{'cases': [...]} gives a list of Responses.");

  py::class_<Model>(m, "ResponseModel",
                    "Cached geometry (thicknesses, loads, points fixed) for repeated solves with new moduli "
                    "and Poisson's ratios (irme::response::ResponseModel). Calls from several threads on one "
                    "model run one at a time; use one model per thread for parallel solves.")
      .def(py::init([](py::object layers_or_case, py::object loads, py::object points, double tol) {
             r::RespondCase c = py::isinstance<r::RespondCase>(layers_or_case) && loads.is_none() && points.is_none()
                                    ? layers_or_case.cast<r::RespondCase>()
                                    : make_case(layers_or_case, loads, points);
             return std::make_unique<Model>(std::move(c), tol);
           }),
           py::arg("case_or_layers"), py::arg("loads") = py::none(), py::arg("points") = py::none(), py::kw_only(),
           py::arg("relative_tolerance") = 1e-8)
      .def("solve",
           [](const Model& mo, py::object moduli_Pa, py::object poisson) {
             const r::Structure s = with_properties(mo.c.structure, mo.c.where, moduli_Pa, poisson);
             std::vector<r::PointResponse> res;
             {
               py::gil_scoped_release release;
               const std::lock_guard<std::mutex> lock(mo.mutex);
               res = mo.model.solve(s);
             }
             r::check_finite_responses(res, mo.c.where);
             return to_python(res);
           },
           py::arg("moduli_Pa") = py::none(), py::arg("poisson") = py::none(),
           "Responses with new layer moduli (Pa, one per layer) and/or Poisson's ratios; None keeps the "
           "case's values.")
      .def_property_readonly("case", [](const Model& mo) { return mo.c; });

  // For bench/python_respond.py: the same solve timed in a C++ loop in this process (seconds per
  // call), so that the binding's overhead is measured under the same machine load.
  m.def("_time_solve_in_cpp", [](const r::RespondCase& c, int n) {
    py::gil_scoped_release release;
    const auto t0 = std::chrono::steady_clock::now();
    std::size_t sink = 0;
    for (int i = 0; i < n; ++i) sink += r::solve(c.structure, c.loads, c.points).size();
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return sink > 0 ? s / n : s;
  });
  m.def("_time_model_solve_in_cpp", [](const Model& mo, const std::vector<double>& moduli_a,
                                       const std::vector<double>& moduli_b, int n, int first) {
    r::Structure a = mo.c.structure, b = mo.c.structure;
    for (std::size_t i = 0; i < a.layers.size(); ++i) a.layers[i].modulus_Pa = moduli_a.at(i), b.layers[i].modulus_Pa = moduli_b.at(i);
    py::gil_scoped_release release;
    const auto t0 = std::chrono::steady_clock::now();
    std::size_t sink = 0;
    for (int i = first; i < first + n; ++i) sink += mo.model.solve(i % 2 ? a : b).size();
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return sink > 0 ? s / n : s;
  });
}

}  // namespace irme::python
