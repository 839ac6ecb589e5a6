// irme/response/layered_elastic.hpp — multilayer linear elastic response (Burmister).
//
// Axisymmetric layered half-space under uniform vertical circular loads, solved by Hankel
// transform; responses of several loads superposed in Cartesian coordinates. Interfaces are
// bonded, frictionless, or a Goodman linear shear spring τ_rz = k·(u_r,lower − u_r,upper).
//
// Units: SI throughout (m, Pa, N, Pa/m). Signs: tension positive, z positive downward from the
// surface, vertical displacement positive downward; strains are tensor components (shear = γ/2);
// principal values ascending. See docs/response.md for the method and its accuracy.
//
// Example:
//   using namespace irme::response;
//   Structure s;
//   s.layers = {{0.15, 3e9, 0.35}, {0.30, 2e8, 0.35}, {kHalfSpace, 5e7, 0.45}};
//   std::vector<CircularLoad> loads = {CircularLoad::from_force_pressure(0, 0, 40e3, 690e3)};
//   std::vector<EvaluationPoint> pts = {{0, 0, 0.15, 1}};     // bottom of layer 1
//   auto r = solve(s, loads, pts);
//   double eps_t = r[0].principal_strain[2];                   // max principal strain
#pragma once

#include <array>
#include <limits>
#include <memory>
#include <string>
#include <vector>
#include "irme/core/error.hpp"
#include "irme/response/radial_weight_cache.hpp"

namespace irme::response {

inline constexpr double kHalfSpace = std::numeric_limits<double>::infinity();

enum class InterfaceType { bonded, frictionless, shear_spring };

// The interface below a finite layer.
struct Interface {
  InterfaceType type = InterfaceType::bonded;
  double spring_stiffness_Pa_per_m = 0.0;  // k >= 0, used when type == shear_spring

  static Interface bonded() { return {}; }
  static Interface frictionless() { return {InterfaceType::frictionless, 0.0}; }
  static Interface shear_spring(double k_Pa_per_m) { return {InterfaceType::shear_spring, k_Pa_per_m}; }
};

struct Layer {
  double thickness_m = kHalfSpace;  // > 0; ignored (may be kHalfSpace) for the last layer
  double modulus_Pa = 0.0;          // E > 0
  double poisson = 0.35;            // 0 < ν <= 0.5
  Interface interface_below{};      // ignored for the last layer
};

// Layers from the top; the last one is the half-space.
struct Structure {
  std::vector<Layer> layers;
  // Throws irme::InputError naming "/layers/<i>/<field>" and the value for: no layers,
  // thickness <= 0 or non-finite, E <= 0, ν outside (0, 0.5], k < 0.
  void validate() const;
  double depth_of_interface_m(std::size_t i) const;  // depth of the bottom of layer i (0-based)
};

// A uniform vertical pressure on a circle centred at (x, y) on the surface (pressure > 0 is
// compression, i.e. pushes down).
struct CircularLoad {
  double x_m = 0.0;
  double y_m = 0.0;
  double pressure_Pa = 0.0;
  double radius_m = 0.0;

  static CircularLoad from_force_pressure(double x_m, double y_m, double force_N, double pressure_Pa);
  static CircularLoad from_force_radius(double x_m, double y_m, double force_N, double radius_m);
  double force_N() const;
};

struct EvaluationPoint {
  double x_m = 0.0;
  double y_m = 0.0;
  double z_m = 0.0;  // >= 0, depth below the surface
  // 1-based layer whose material is used for a point on an interface (within 1e-9 m);
  // 0 = the upper layer. A point not on an interface must lie in the layer it names (or 0).
  int layer = 0;
  // true: only the vertical components are computed, stress_Pa.zz and strain.zz (the latter with
  // the in-plane stress sum, which needs the same Bessel weights), the other stress and strain
  // components and the principal values are left zero; half of the stress integrals are saved.
  // strain.zz equals the full point's to rounding (~1e-16 relative).
  bool vertical_only = false;
};

struct SymmetricTensor {
  double xx = 0, yy = 0, zz = 0, xy = 0, xz = 0, yz = 0;
};

struct PointResponse {
  std::array<double, 3> displacement_m{};      // x, y, z (z positive down)
  SymmetricTensor stress_Pa;                   // tension positive
  SymmetricTensor strain;                      // tensor components, m/m
  std::array<double, 3> principal_stress_Pa{}; // ascending
  std::array<double, 3> principal_strain{};    // ascending
  int layer = 0;                               // 1-based layer whose material was used
};

struct SolverOptions {
  // Target relative accuracy of the wavenumber integrals. Default meets the brief's 1e-6 (bonded,
  // below surface) / 1e-5 (surface, frictionless, springs) against the converged references.
  double relative_tolerance = 1e-8;
  // Gauss–Legendre nodes per wavenumber panel of the kernel: 12 (default) or 8. With 8 the
  // answers move by 1e-7 to 6e-6 relative (every reference case within 1e-5, not the 1e-6 that
  // 12 meets below the surface) and a solve has a third fewer wavenumbers; the design run uses 8
  // (docs/design-simulation.md "Speed"), `respond` and `simulate` 12. Throws InputError otherwise.
  int kernel_order = 12;
  // A point in the top layer at depth z and distance r > a from a load of radius a is evaluated
  // as the homogeneous half-space field of the top layer's material (closed form in depth, a
  // 16-node quadrature round the load) plus the layered-minus-half-space residual when
  // (r + a)/z exceeds this ratio and (r² − a²)/(2az) >= 2. The direct Hankel integral costs in
  // proportion to (r + a)/z; the split costs the same at any z. Results agree to ~1e-10 either
  // way. +infinity disables the split (used by the tests).
  double near_surface_split_ratio = 100.0;
  // false: principal_stress_Pa and principal_strain are left zero (two 3×3 eigenvalue problems per
  // point saved, for callers that superpose the tensors of several models themselves).
  bool principal_values = true;
  // false: displacement_m is left zero (the two displacement integrals of every load–point pair
  // are skipped; the stresses and strains are the same to the last bit), for callers that need
  // strains only.
  bool displacements = true;
  // > 0: the wavenumber grid's reference depth H0 (m) instead of 3× the structure's Odemark
  // equivalent depth (detail/grid.hpp), so that models of different structures lay out the same
  // panels (and can share radial_weight_cache). Taken only where it resolves the structure at
  // least as finely as its own H0 would after the re-layout margin (the structure's equivalent
  // depth at most 1.25·H0/3, the rule ResponseModel applies to new moduli); otherwise, and at 0,
  // the structure's own H0. The answers move by the grid's quadrature error (below 1e-6 at
  // kernel_order 8).
  double reference_depth_m = 0.0;
  // Non-null: the Bessel weights are looked up in and added to this cache (thread-safe, shared
  // between models; radial_weight_cache.hpp). The answers are the same to the last bit.
  std::shared_ptr<RadialWeightCache> radial_weight_cache;
};

// Bad input about one evaluation point: where() is "/points/<i>[/field]" (as every InputError)
// and point() is i, so that a caller that built the points from its own fields can name its field
// without parsing where().
class PointError : public InputError {
 public:
  PointError(std::size_t point, std::string where, std::string message)
      : InputError(std::move(where), std::move(message)), point_(point) {}
  std::size_t point() const noexcept { return point_; }

 private:
  std::size_t point_;
};

// One-shot solve: validates the input (throws irme::InputError) and returns one response per
// point, in order. Thread-safe (no shared state). Results do not depend on which other points
// are requested, nor on the unit system (the method is dimensionless).
std::vector<PointResponse> solve(const Structure& structure, const std::vector<CircularLoad>& loads,
                                 const std::vector<EvaluationPoint>& points,
                                 const SolverOptions& options = {});

// Cached geometry for the incremental-recursive loop: the layer thicknesses, the loads and the
// points are fixed at construction; moduli, Poisson's ratios and interface conditions may change
// at every call to solve(). Everything that depends on geometry only (wavenumber grid, Bessel
// values, quadrature weights) is computed once. The wavenumber grid is laid out on the
// structure's equivalent depth; if later moduli raise it by more than 1.25× (upper layers about
// three times stiffer than at construction), solve() lays the grid out again (~0.6 ms on the
// seed section) so that accuracy is kept. Not thread-safe for concurrent solve() calls on
// one object (scratch buffers are reused); use one object per thread.
class ResponseModel {
 public:
  // `structure` gives the thicknesses (and initial properties, used to lay out the wavenumber
  // grid). Throws irme::InputError as solve() does.
  ResponseModel(const Structure& structure, std::vector<CircularLoad> loads,
                std::vector<EvaluationPoint> points, const SolverOptions& options = {});
  ~ResponseModel();
  ResponseModel(ResponseModel&&) noexcept;
  ResponseModel& operator=(ResponseModel&&) noexcept;

  // `structure` must have the same number of layers and the same thicknesses as at construction
  // (throws irme::InputError otherwise); its moduli, ν and interfaces are used.
  std::vector<PointResponse> solve(const Structure& structure) const;
  // The same into `out` (resized to the points; its storage is reused between calls).
  void solve(const Structure& structure, std::vector<PointResponse>& out) const;

  // solve() in stages, so that one solve can run on several threads, with the same results to
  // the last bit: begin(structure, out) (checks, resizes `out`; `structure` must outlive the
  // stages); then nodes(part, parts) for every part = 0 … parts − 1 (the wavenumber nodes in
  // parts: any order, concurrently); then, once every part is done, evaluate(first, last, out)
  // over point ranges [first, last) that cover the points (any order, concurrently).
  void begin(const Structure& structure, std::vector<PointResponse>& out) const;
  void nodes(std::size_t part, std::size_t parts) const;
  void evaluate(std::size_t first_point, std::size_t last_point, std::vector<PointResponse>& out) const;
  // The stages for callers that need strains only: begin(structure) (begin() without its
  // output), nodes(), then evaluate_strains(): out[p] is the strain of point p, the same to the
  // last bit (`out` is grown to the points if shorter; other elements are left as they are).
  void begin(const Structure& structure) const;
  void evaluate_strains(std::size_t first_point, std::size_t last_point, std::vector<SymmetricTensor>& out) const;
  // The work of evaluate() for one point (products of its wavenumber integrals), for splitting
  // point ranges evenly.
  std::size_t evaluation_work(std::size_t point) const;

  const std::vector<CircularLoad>& loads() const;
  const std::vector<EvaluationPoint>& points() const;
  // The reference depth H0 of the current wavenumber grid, m (SolverOptions::reference_depth_m).
  double reference_depth_m() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace irme::response
