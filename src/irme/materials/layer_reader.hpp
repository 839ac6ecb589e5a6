// irme/materials/layer_reader.hpp — the one reader of the part of a layer object that every file
// kind shares: `irme respond` files (docs/respond-format.md), HVS projects
// (docs/project-file.md) and design projects (docs/design-project.md).
//
//   {"name": "HMA top lift",          a label (non-empty, no control characters: io::check_label):
//                                     required in HVS and design files, optional in respond
//    "thickness": "63 mm",            length, m or a unit string, > 0 and between 1 mm and 100 m
//                                     (io::layer_thickness); required except on the last layer
//                                     (the half-space), where it is refused
//    "poisson": 0.35,                 plain number in (0, 0.5]; default 0.35 in HVS and design
//                                     files, required in respond files
//    "interface_below": "bonded"}     materials::read_interface (default bonded); refused on the
//                                     last layer
//
// A key whose value is null counts as not given, in every file kind. The rest of a layer is the
// caller's: its modulus ("modulus" in respond files; "type" with "material" or the unbound model
// in HVS and design files) and its check of unknown keys (the caller lists these four too). Errors
// are irme::InputError naming the member's JSON pointer ("/layers/1/thickness") and the value, the
// same text in every file kind:
//   /layers/1/thickness: must be > 0, got -0.084
//   /layers/0/thickness: must be between 1 mm and 100 m (a pavement layer), got 1e+308 m
//   /layers/1/poisson: Poisson's ratio must be in (0, 0.5], got 0.55
//   /layers/4/thickness: the last layer is the half-space and has no thickness (got 0.2); remove it, or add a layer below it
//   /layers/4/interface_below: the last layer is the half-space and has no interface below it
//   /layers/1/name: must not be empty
//   /layers/0/name: must not contain control characters (U+0000-U+001F, U+007F), got "HMA\ntop"
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "irme/materials/interface_slip.hpp"

namespace irme::materials {

// The shared part of a layer, in SI.
struct LayerCommon {
  std::string name;               // "" when not given (respond files only)
  double thickness_m = 0.0;       // 1 mm .. 100 m; +inf for the last layer (half-space)
  double poisson = 0.35;          // (0, 0.5]
  InterfaceSpec interface_below;  // bonded unless given; bonded for the last layer
};

// What differs between the file kinds: whether a name is required, and the default Poisson's
// ratio (nullopt: required).
struct LayerRules {
  bool name_required = true;
  std::optional<double> default_poisson = 0.35;
};
// HVS and design projects: a name is required, Poisson's ratio defaults to 0.35.
inline constexpr LayerRules kProjectLayerRules{true, 0.35};
// Respond files: the name is optional (a label, not used in the outputs), Poisson's ratio required.
inline constexpr LayerRules kRespondLayerRules{false, std::nullopt};

// Reads the shared part of the layer object `layer` at JSON pointer `where`; `last` marks the
// half-space. Throws InputError (see above); does not check for unknown keys.
LayerCommon read_layer_common(const nlohmann::json& layer, const std::string& where, bool last, const LayerRules& rules);

}  // namespace irme::materials
