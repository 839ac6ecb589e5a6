// irme/materials/material_file.hpp — the asphalt material file (JSON): a master curve, an
// optional fatigue model, and an optional "fit" block written by the fitting commands.
//
//   {"name": "HVS top lift",
//    "master_curve": {"delta": 2.301, "alpha": 1.855, "beta": -0.3984, "gamma": 0.938905,
//                     "aT": 1.354133, "A": 9.6307, "VTS": -3.5047,
//                     "reference_temperature_C": 20, "temperature_scale": "K",
//                     "loading_time": "1/(2*pi*f)"},
//    "fatigue": {"A": 14.47997, "alpha0": 0.09845, "alpha1": 0, "beta": -3.75102,
//                "gamma": -1.87551, "delta": 0, "strain_ref_microstrain": 200, "E_ref_MPa": 3000},
//    "fit": {...}}
//
// Units are those of the models (seed paper Eqs 1–6, docs/materials.md): log10 of the modulus in
// MPa, reduced time in s, A–VTS for η in cP; fatigue in millions of loads, microstrain and MPa.
// Strict: unknown keys are InputErrors naming the JSON pointer; "fit" may hold anything and is
// kept verbatim. Optional keys and their defaults: master_curve/reference_temperature_C 20,
// temperature_scale "K" ("R" converts A on reading: A_K = A_R + VTS·log10(9/5)), loading_time
// "1/(2*pi*f)" ("1/f" the alternative); fatigue/alpha1 0, delta 0, strain_ref_microstrain 200,
// E_ref_MPa 3000. material_to_json writes every key (always with "temperature_scale": "K"), so
// material_from_json(material_to_json(m)) == m exactly, and a file that spells every key in
// kelvin reads and writes back to the same JSON value.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "irme/materials/fatigue.hpp"
#include "irme/materials/master_curve.hpp"

namespace irme::materials {

struct AsphaltMaterial {
  std::string name;
  MasterCurve master_curve;
  std::optional<FatigueModel> fatigue;
  nlohmann::json fit;  // null if absent

  friend bool operator==(const AsphaltMaterial&, const AsphaltMaterial&) = default;
};

// Reads a material from JSON; `where` is the pointer of the object ("" for a whole file). Throws
// irme::InputError naming the offending pointer and value.
AsphaltMaterial material_from_json(const nlohmann::json& value, const std::string& where);
// The "master_curve" and "fatigue" objects of a material, read with the same checks, for every
// caller that gets a model's parameters elsewhere (the Python module's MasterCurve and
// FatigueModel constructors); `where` is the object's JSON pointer.
MasterCurve master_curve_from_json(const nlohmann::json& value, const std::string& where);
FatigueModel fatigue_from_json(const nlohmann::json& value, const std::string& where);
// Reads a material file; errors name "<file>: /pointer".
AsphaltMaterial read_material_file(const std::filesystem::path& path);
// The JSON object of a material (see above).
nlohmann::json material_to_json(const AsphaltMaterial& material);

// The fatigue model of a material, or InputError(where, "material '<name>' has no fatigue block").
const FatigueModel& require_fatigue(const AsphaltMaterial& material, const std::string& where);

// Spelling of the loading-time convention in material files: "1/(2*pi*f)" or "1/f".
std::string loading_time_convention_name(LoadingTimeConvention c);

}  // namespace irme::materials
