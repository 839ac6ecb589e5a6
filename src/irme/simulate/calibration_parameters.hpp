// irme/simulate/calibration_parameters.hpp — the typed "parameter → field of Project" mapping
// that `calibrate` uses: the project is parsed once, and each trial parameter vector is applied
// to a copy of that typed project (no JSON re-parse per residual evaluation).
//
// A parameter is named by the JSON pointer of its value in the project file (docs/calibration.md),
// in SI units as a plain number. The pointers that can be calibrated are those of the real-valued
// project fields (`kCalibratablePointers`, <i>/<j> any layer / phase / point index):
//   /shift_factor
//   /layers/<i>/material/master_curve/<key>, /layers/<i>/material/fatigue/<key> of an inline
//     material (the material object is read again by the one material reader, material_from_json,
//     so its checks and conversions apply; the rest of the project is not)
//   /layers/<i>/thickness, /poisson, /E0, /stiffness_factor, /S_ref, /S_ref_Nmm, /load_exponent,
//     /P_ref, /min_factor, /interface_below/shear_spring, /interface_below/k,
//     /interface_below/points/<j>/0 (ESAL), /interface_below/points/<j>/1 (k)
//   /traffic/dual_spacing, /tyre_pressure, /speed, /wander/half_width, /wander/offsets/<j>,
//     /wander/shares/<j>, /phases/<j>/wheel_load, /phases/<j>/repetitions, /phases/<j>/repetitions_per_hour
//   /temperature (a number), /temperature/constant_C, /temperature/daily_cycle/mean_C,
//     /amplitude_C, /peak_hour, /damping_depth
//   /measurements/anchor_depth, /speed, /position/x, /position/y
//   /simulation/slipped_below, /full_bond, /full_slip, /max_damage, /strain_floor_microstrain
// Each trial value is checked as parse_project() and project_for_measurements() check that field
// (ranges, whole numbers for repetitions, full_bond > full_slip, depths above the anchor, ...),
// so apply() gives exactly the Project that parsing the document with those values would give,
// or throws InputError when parsing would.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "irme/simulate/hvs_simulation.hpp"
#include "irme/simulate/project.hpp"

namespace irme::simulate {

// The patterns above, one line each (for errors and --help).
extern const char* const kCalibratablePointers;

class ProjectParameters {
 public:
  // `base` is the project parsed from `document` (with project_for_measurements' measurement
  // rows); `document_depths_m` the MDD depths of the document (/measurements/depths) and
  // `measured` the rows the fit uses (their depths and repetitions are checked against the
  // anchor depth and the length of the test). Throws InputError("--parameter", ...) for a
  // pointer that is not one of the calibratable values (the document is assumed valid).
  ProjectParameters(const nlohmann::json& document, Project base, std::vector<double> document_depths_m,
                    const std::vector<DeflectionRow>& measured, const std::vector<std::string>& pointers);

  std::size_t size() const { return targets_.size(); }
  const Project& base() const { return base_; }

  // A copy of the base project with parameter i set to values[i] (SI). Throws InputError naming
  // the pointer for a value the project file would refuse there.
  Project apply(const std::vector<double>& values) const;

 private:
  enum class Field {
    shift_factor, material,
    thickness, poisson, E0, stiffness_factor, S_ref, S_ref_Nmm, load_exponent, P_ref, min_factor,
    spring_k, slip_esal, slip_k,
    dual_spacing, tyre_pressure, traffic_speed, wander_half_width, wander_offset, wander_share,
    phase_wheel_load, phase_repetitions, phase_rate,
    temperature_constant, mean_C, amplitude_C, peak_hour, damping_depth,
    anchor_depth, measurement_speed, position_x, position_y,
    slipped_below, full_bond, full_slip, max_damage, strain_floor,
  };
  struct Target {
    std::string pointer;
    Field field;
    std::size_t index = 0;  // layer, phase, wander position
    std::size_t sub = 0;    // slip-table point
    std::string member;     // material: the pointer inside the material object
  };
  struct Phase {
    double load_N, repetitions, rate;
  };
  Project base_;
  std::vector<Target> targets_;
  std::vector<Phase> phases_;         // /traffic/phases as read (when traffic is given as phases)
  std::vector<double> wander_shares_;  // /traffic/wander/shares as read, before normalising
  std::map<std::size_t, nlohmann::json> materials_;  // layer -> its inline material object
  std::vector<double> document_depths_m_;
  std::vector<double> measured_depths_m_;
  double max_measured_repetitions_ = 0.0;
};

}  // namespace irme::simulate
