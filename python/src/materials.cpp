// python/src/materials.cpp — asphalt master curve, fatigue law and the 4PB beam (irme/materials).
#include <cmath>

#include <fmt/core.h>

#include "common.hpp"
#include "irme/core/error.hpp"
#include "irme/materials/material_file.hpp"
#include "irme/materials/time_hardening.hpp"

namespace irme::python {
namespace {

namespace mat = irme::materials;

mat::LoadingTimeConvention convention(const std::string& s) {
  if (s == "1/(2*pi*f)") return mat::LoadingTimeConvention::inverse_angular_frequency;
  if (s == "1/f") return mat::LoadingTimeConvention::inverse_frequency;
  throw InputError("loading_time", "expected \"1/(2*pi*f)\" or \"1/f\", got \"" + s + "\"");
}

// The CLI's checks (irme modulus / fatigue-test), with the argument's Python name as the field.
void check_temperature(double T) {
  if (!(T > -273.15))
    throw InputError("temperature_C", fmt::format("temperature must be above absolute zero (-273.15 C), got {}", T));
}
void check_positive(double v, const char* field, const char* what) {
  if (!(v > 0.0)) throw InputError(field, fmt::format("{} must be positive, got {}", what, v));
}
void check_damage(double w) {
  if (!(w >= 0.0 && w < 1.0)) throw InputError("damage", fmt::format("damage must be in [0, 1), got {}", w));
}
double finite_modulus(double E, double T, double lt) {
  if (!(std::isfinite(E) && E > 0.0))
    throw InputError("temperature_C", fmt::format("the master curve gives no finite modulus at {} C and loading "
                                                  "time {} s (got {})", T, lt, E));
  return E;
}

void check_positive_finite(double v, const char* field, const char* what) {
  if (!(v > 0.0 && std::isfinite(v))) throw InputError(field, fmt::format("{} must be positive and finite, got {}", what, v));
}

// The beam functions go through `irme fatigue-test`'s checks (materials::checked_*), naming the
// Python arguments.
const mat::BeamTestFields& beam_fields() {
  static const mat::BeamTestFields f{"temperature_C", "frequency_Hz", "strain_microstrain", "shift_factor",
                                     "ratio",         "cycles",       "fatigue.alpha0"};
  return f;
}

// A reader error about a model's parameter, with the argument's name as the field ("/delta" ->
// "delta") and, if the reader's message does not show it, the value.
[[noreturn]] void rethrow_as_argument(const InputError& e, const nlohmann::json& j) {
  std::string field = e.where();
  if (!field.empty() && field.front() == '/') field.erase(0, 1);
  std::string message = e.message();
  if (message.find("got") == std::string::npos && j.contains(field) && j.at(field).is_number())
    message += fmt::format(", got {}", j.at(field).get<double>());
  throw InputError(field, message);
}

// The model objects through the material-file reader's checks (one rule for a file, a dict and
// the constructors): the object as the reader would find it in a file, read back.
mat::MasterCurve checked(const mat::MasterCurve& c) {
  mat::AsphaltMaterial a;
  a.master_curve = c;
  const nlohmann::json j = mat::material_to_json(a).at("master_curve");
  try {
    return mat::master_curve_from_json(j, "");
  } catch (const InputError& e) {
    rethrow_as_argument(e, j);
  }
}
mat::FatigueModel checked(const mat::FatigueModel& f) {
  mat::AsphaltMaterial a;
  a.fatigue = f;
  const nlohmann::json j = mat::material_to_json(a).at("fatigue");
  try {
    return mat::fatigue_from_json(j, "");
  } catch (const InputError& e) {
    rethrow_as_argument(e, j);
  }
}

// A parameter attribute whose setter checks the changed model as the constructor does.
template <class Model>
void checked_attribute(py::class_<Model>& cls, const char* name, double Model::*member) {
  cls.def_property(
      name, [member](const Model& m) { return m.*member; },
      [member](Model& m, double v) {
        Model changed = m;
        changed.*member = v;
        m = checked(changed);
      });
}

}  // namespace

void bind_materials(py::module_& m) {
  py::class_<mat::MasterCurve> master_curve(
      m, "MasterCurve",
      "HMA stiffness master curve (seed paper Eqs 1-4): log10 E(MPa) = delta + alpha*(1 - damage)/(1 + exp(beta + "
      "gamma*log10 tr)); A, VTS for T in kelvin. The parameters are checked as the material-file reader checks "
      "them (at construction and when an attribute is set).");
  master_curve
      .def(py::init([](double delta, double alpha, double beta, double gamma, double aT, double A, double VTS,
                       double reference_temperature_C, const std::string& loading_time) {
             return checked(mat::MasterCurve{delta, alpha, beta, gamma, aT, A, VTS, reference_temperature_C,
                                             convention(loading_time)});
           }),
           py::arg("delta"), py::arg("alpha"), py::arg("beta"), py::arg("gamma"), py::arg("aT"),
           py::arg("A") = 9.6307, py::arg("VTS") = -3.5047, py::arg("reference_temperature_C") = 20.0,
           py::arg("loading_time") = "1/(2*pi*f)");
  for (const auto& [name, member] : {std::pair{"delta", &mat::MasterCurve::delta}, std::pair{"alpha", &mat::MasterCurve::alpha},
                                     std::pair{"beta", &mat::MasterCurve::beta}, std::pair{"gamma", &mat::MasterCurve::gamma},
                                     std::pair{"aT", &mat::MasterCurve::aT}, std::pair{"A", &mat::MasterCurve::A},
                                     std::pair{"VTS", &mat::MasterCurve::VTS},
                                     std::pair{"reference_temperature_C", &mat::MasterCurve::reference_temperature_C}})
    checked_attribute(master_curve, name, member);
  master_curve
      .def_property_readonly("loading_time",
                             [](const mat::MasterCurve& c) { return mat::loading_time_convention_name(c.loading_time); })
      .def("modulus_MPa",
           py::vectorize([](const mat::MasterCurve* c, double temperature_C, double loading_time_s, double damage) {
             check_temperature(temperature_C);
             check_positive(loading_time_s, "loading_time_s", "loading time");
             check_damage(damage);
             return finite_modulus(c->modulus_MPa(temperature_C, loading_time_s, damage), temperature_C, loading_time_s);
           }),
           py::arg("temperature_C"), py::arg("loading_time_s"), py::arg("damage") = 0.0,
           "Modulus (MPa) at temperatures (C) and loading times (s); NumPy broadcasting over all arguments.")
      .def("modulus_at_frequency_MPa",
           py::vectorize([](const mat::MasterCurve* c, double temperature_C, double frequency_Hz, double damage) {
             check_temperature(temperature_C);
             check_positive(frequency_Hz, "frequency_Hz", "frequency");
             check_damage(damage);
             const double lt = c->loading_time_at_frequency_s(frequency_Hz);
             return finite_modulus(c->modulus_MPa(temperature_C, lt, damage), temperature_C, lt);
           }),
           py::arg("temperature_C"), py::arg("frequency_Hz"), py::arg("damage") = 0.0,
           "Modulus (MPa) at laboratory frequencies (Hz) with the curve's loading-time convention; vectorised.")
      .def("log10_reduced_time",
           py::vectorize([](const mat::MasterCurve* c, double temperature_C, double loading_time_s) {
             check_temperature(temperature_C);
             check_positive(loading_time_s, "loading_time_s", "loading time");
             return c->log10_reduced_time(temperature_C, loading_time_s);
           }),
           py::arg("temperature_C"), py::arg("loading_time_s"), "log10 of the reduced time (s); vectorised.")
      .def("loading_time_at_frequency_s",
           py::vectorize([](const mat::MasterCurve* c, double f) {
             check_positive(f, "frequency_Hz", "frequency");
             return c->loading_time_at_frequency_s(f);
           }),
           py::arg("frequency_Hz"))
      .def("to_dict", [](const mat::MasterCurve& c) {
        mat::AsphaltMaterial a;
        a.master_curve = c;
        return from_json(mat::material_to_json(a).at("master_curve"));
      })
      .def("__eq__", [](const mat::MasterCurve& a, const mat::MasterCurve& b) { return a == b; })
      .def("__repr__", [](const mat::MasterCurve& c) {
        return fmt::format("MasterCurve(delta={}, alpha={}, beta={}, gamma={}, aT={}, A={}, VTS={}, "
                           "reference_temperature_C={}, loading_time='{}')",
                           c.delta, c.alpha, c.beta, c.gamma, c.aT, c.A, c.VTS, c.reference_temperature_C,
                           mat::loading_time_convention_name(c.loading_time));
      });

  py::class_<mat::FatigueModel> fatigue_model(
      m, "FatigueModel",
      "CalME fatigue law (seed paper Eqs 4-6): damage = (MN/(phi*MNp))^a, a = exp(alpha0 + alpha1*T), MNp = "
      "A*(ue/ue_ref)^beta*(E/E_ref)^gamma*(Ei/E_ref)^delta. The parameters are checked as the material-file "
      "reader checks them (at construction and when an attribute is set).");
  fatigue_model.def(py::init([](double A, double alpha0, double beta, double gamma, double alpha1, double delta,
                                double strain_ref_microstrain, double E_ref_MPa) {
                      return checked(
                          mat::FatigueModel{A, alpha0, alpha1, beta, gamma, delta, strain_ref_microstrain, E_ref_MPa});
                    }),
                    py::arg("A"), py::arg("alpha0"), py::arg("beta"), py::arg("gamma"), py::arg("alpha1") = 0.0,
                    py::arg("delta") = 0.0, py::arg("strain_ref_microstrain") = 200.0, py::arg("E_ref_MPa") = 3000.0);
  for (const auto& [name, member] :
       {std::pair{"A", &mat::FatigueModel::A}, std::pair{"alpha0", &mat::FatigueModel::alpha0},
        std::pair{"alpha1", &mat::FatigueModel::alpha1}, std::pair{"beta", &mat::FatigueModel::beta},
        std::pair{"gamma", &mat::FatigueModel::gamma}, std::pair{"delta", &mat::FatigueModel::delta},
        std::pair{"strain_ref_microstrain", &mat::FatigueModel::strain_ref_microstrain},
        std::pair{"E_ref_MPa", &mat::FatigueModel::E_ref_MPa}})
    checked_attribute(fatigue_model, name, member);
  fatigue_model
      .def("allowable_MN",
           py::vectorize([](const mat::FatigueModel* f, double strain_microstrain, double E_MPa, double Ei_MPa) {
             check_positive(strain_microstrain, "strain_microstrain", "strain (microstrain)");
             check_positive(E_MPa, "E_MPa", "modulus");
             check_positive(Ei_MPa, "Ei_MPa", "intact modulus");
             return mat::allowable_MN(*f, strain_microstrain, E_MPa, Ei_MPa);
           }),
           py::arg("strain_microstrain"), py::arg("E_MPa"), py::arg("Ei_MPa"),
           "Fatigue life MNp (millions of loads) at tensile strains (microstrain), damaged and intact moduli "
           "(MPa); vectorised.")
      .def("damage_exponent", py::vectorize([](const mat::FatigueModel* f, double T) { return mat::damage_exponent(*f, T); }),
           py::arg("temperature_C"), "a = exp(alpha0 + alpha1*T); vectorised.")
      .def("damage_after_block",
           py::vectorize([](const mat::FatigueModel* f, double damage, double delta_MN, double strain_microstrain,
                            double E_MPa, double Ei_MPa, double temperature_C, double shift_factor) {
             check_damage(damage);
             if (!(delta_MN >= 0.0 && std::isfinite(delta_MN)))
               throw InputError("delta_MN", fmt::format("the loads of the block (millions) must be >= 0 and finite, "
                                                        "got {}", delta_MN));
             // A strain <= 0 (compression) does no damage; only a number is required.
             if (!std::isfinite(strain_microstrain))
               throw InputError("strain_microstrain",
                                fmt::format("strain (microstrain) must be a finite number, got {}", strain_microstrain));
             check_positive_finite(E_MPa, "E_MPa", "modulus");
             check_positive_finite(Ei_MPa, "Ei_MPa", "intact modulus");
             check_temperature(temperature_C);
             check_positive_finite(shift_factor, "shift_factor", "shift factor");
             return mat::damage_after_block(*f, damage, delta_MN, strain_microstrain, E_MPa, Ei_MPa, temperature_C,
                                            shift_factor);
           }),
           py::arg("damage"), py::arg("delta_MN"), py::arg("strain_microstrain"), py::arg("E_MPa"), py::arg("Ei_MPa"),
           py::arg("temperature_C"), py::arg("shift_factor") = 1.0,
           "Time-hardening damage after delta_MN million loads under constant conditions (capped at 0.999); "
           "vectorised. damage in [0, 1), delta_MN >= 0, E_MPa, Ei_MPa and shift_factor > 0 (a strain <= 0 "
           "does no damage); anything else raises ValueError naming the argument.")
      .def("to_dict", [](const mat::FatigueModel& f) {
        mat::AsphaltMaterial a;
        a.fatigue = f;
        return from_json(mat::material_to_json(a).at("fatigue"));
      })
      .def("__eq__", [](const mat::FatigueModel& a, const mat::FatigueModel& b) { return a == b; })
      .def("__repr__", [](const mat::FatigueModel& f) {
        return fmt::format("FatigueModel(A={}, alpha0={}, beta={}, gamma={}, alpha1={}, delta={}, "
                           "strain_ref_microstrain={}, E_ref_MPa={})",
                           f.A, f.alpha0, f.beta, f.gamma, f.alpha1, f.delta, f.strain_ref_microstrain, f.E_ref_MPa);
      });

  py::class_<mat::AsphaltMaterial>(m, "Material", "An asphalt material file: name, master curve, fatigue (or None), fit.")
      .def_readwrite("name", &mat::AsphaltMaterial::name)
      .def_readwrite("master_curve", &mat::AsphaltMaterial::master_curve)
      .def_readwrite("fatigue", &mat::AsphaltMaterial::fatigue)
      .def_property_readonly("fit", [](const mat::AsphaltMaterial& a) { return from_json(a.fit); })
      .def("to_dict", [](const mat::AsphaltMaterial& a) { return from_json(mat::material_to_json(a)); })
      .def("__repr__", [](const mat::AsphaltMaterial& a) { return "<irme.Material '" + a.name + "'>"; });

  m.def("read_material", [](const std::string& path) { return mat::read_material_file(path); }, py::arg("path"),
        "Reads a material file (docs/materials.md); bad content raises ValueError naming the file and pointer.");
  m.def("material_from_dict", [](py::object d) { return mat::material_from_json(to_json(d), ""); }, py::arg("material"),
        "A material from a dict in the material-file format.");

  m.def("beam_curve",
        [](const mat::MasterCurve& mc, const mat::FatigueModel& f, double temperature_C, double frequency_Hz,
           double strain_microstrain, py::array_t<double, py::array::c_style | py::array::forcecast> cycles,
           double shift_factor) {
          const mat::BeamTest b{temperature_C, frequency_Hz, strain_microstrain, shift_factor};
          std::vector<double> n(cycles.data(), cycles.data() + cycles.size());
          std::vector<mat::BeamPoint> pts;
          {
            py::gil_scoped_release release;
            pts = mat::checked_beam_response(mc, f, b, n, beam_fields());
          }
          std::vector<double> E, ratio, damage;
          for (const auto& p : pts) {
            E.push_back(p.stiffness_MPa);
            ratio.push_back(p.stiffness_ratio);
            damage.push_back(p.damage);
          }
          py::dict d;
          d["cycles"] = to_array(n);
          d["stiffness_MPa"] = to_array(E);
          d["stiffness_ratio"] = to_array(ratio);
          d["damage"] = to_array(damage);
          return d;
        },
        py::arg("master_curve"), py::arg("fatigue"), py::arg("temperature_C"), py::arg("frequency_Hz"),
        py::arg("strain_microstrain"), py::arg("cycles"), py::kw_only(), py::arg("shift_factor") = 1.0,
        "Constant-strain 4PB beam (continuous time hardening, closed form): dict of arrays cycles, "
        "stiffness_MPa, stiffness_ratio (E/Ei), damage at the given cycle counts (load cycles). The checks of "
        "`irme fatigue-test`; a count at which the damage would reach 1 (the stiffness its floor 10^delta) "
        "raises ValueError.");
  m.def("cycles_to_stiffness_ratio",
        py::vectorize([](const mat::MasterCurve* mc, const mat::FatigueModel* f, double temperature_C,
                         double frequency_Hz, double strain_microstrain, double ratio, double shift_factor) {
          const mat::BeamTest b{temperature_C, frequency_Hz, strain_microstrain, shift_factor};
          return mat::checked_cycles_to_stiffness_ratio(*mc, *f, b, ratio, beam_fields());
        }),
        py::arg("master_curve"), py::arg("fatigue"), py::arg("temperature_C"), py::arg("frequency_Hz"),
        py::arg("strain_microstrain"), py::arg("ratio") = 0.5, py::kw_only(), py::arg("shift_factor") = 1.0,
        "Cycles for a constant-strain beam to fall to stiffness ratio E/Ei = ratio (exact); vectorised. The "
        "checks of `irme fatigue-test --until-stiffness-ratio`: a ratio below the floor 10^delta/Ei raises "
        "ValueError.");
}

}  // namespace irme::python
