// irme/response/respond_io.hpp — the `irme respond` file formats (docs/respond-format.md).
//
// Input: one case {"layers": [...], "loads": [...], "points": [...]} or a batch
// {"cases": [case, ...]}. Numbers are SI; strings with a unit ("63 mm", "6 GPa", "20 kN",
// "1 MPa/mm") are converted (irme/core/units.hpp). Parsing is strict: unknown keys, missing
// fields, out-of-range values and unknown units throw irme::InputError naming the JSON pointer
// of the field ("/cases/2/layers/1/poisson") and the offending value.
// Output: JSON {"points": [...]} (or {"cases": [{"points": [...]}, ...]}) or CSV, one row per
// point. Units: SI (m, Pa, m/m); signs as in layered_elastic.hpp.
//
// Example:
//   auto input = irme::response::parse_respond_input(irme::io::read_json_file("in.json"));
//   auto results = irme::response::solve_respond_input(input);
//   std::string text = irme::response::respond_output_json(input, results).dump(2);
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "irme/response/layered_elastic.hpp"

namespace irme::response {

struct RespondCase {
  Structure structure;
  std::vector<CircularLoad> loads;
  std::vector<EvaluationPoint> points;
  std::string where;  // JSON pointer of the case ("" for a single case, "/cases/3" in a batch)
};

struct RespondInput {
  bool batch = false;  // the input had {"cases": [...]}
  std::vector<RespondCase> cases;
};

// Parses one case object; `where` is its JSON pointer ("" at the top level).
RespondCase parse_respond_case(const nlohmann::json& j, const std::string& where);
// Parses a whole input file (single case or batch).
RespondInput parse_respond_input(const nlohmann::json& j);

// The respond reader's rule for a layer modulus (docs/respond-format.md): positive, and
// between 1 kPa and 1e13 Pa (kModulusRange_Pa; a NaN is outside it). Throws InputError at `field`
// ("/layers/<i>/modulus") naming the value; `given`, if not empty, is the value as written in the
// input, shown in parentheses after the number.
void check_layer_modulus(double modulus_Pa, const std::string& field, const std::string& given = "");

// What the reader guarantees of a case's structure, for a structure whose moduli or Poisson's
// ratios were changed after it was read (the Python ResponseModel.solve): every layer's modulus
// by check_layer_modulus, then Structure::validate() (ν, thicknesses, interfaces, the ratio of
// the moduli). Errors name "<where>/layers/<i>/<field>".
void validate_respond_structure(const Structure& structure, const std::string& where = "");

// Throws irme::NumericalError naming "<where>/points/<i>" if a response is not finite, as
// solve_respond_case does (for the responses of a cached ResponseModel).
void check_finite_responses(const std::vector<PointResponse>& responses, const std::string& where = "");

// Solves one case; InputErrors from the engine (e.g. a point's layer) are re-thrown with the
// case's pointer prefixed. Throws irme::NumericalError if a result is not finite (exit 3).
std::vector<PointResponse> solve_respond_case(const RespondCase& c, const SolverOptions& o = {});
std::vector<std::vector<PointResponse>> solve_respond_input(const RespondInput& in,
                                                            const SolverOptions& o = {});

// {"points": [...]} for one case (keys in the documented order).
nlohmann::ordered_json respond_results_to_json(const RespondCase& c, const std::vector<PointResponse>& r);
// The whole output: {"points": ...} or {"cases": [{"points": ...}, ...]}.
nlohmann::ordered_json respond_output_json(const RespondInput& in,
                                   const std::vector<std::vector<PointResponse>>& results);
// CSV with a header row; columns in docs/respond-format.md (respond_csv_columns()).
const std::vector<std::string>& respond_csv_columns();
std::string respond_output_csv(const RespondInput& in,
                               const std::vector<std::vector<PointResponse>>& results);

}  // namespace irme::response
