// irme/core/ranges.hpp — the physical ranges input values are checked against where they are read.
//
// Values outside these ranges are not pavement materials or loads; inside them every engine
// computation stays finite. A reader refuses a value outside with InputError naming the field and
// the value (exit 2), so that no absurd value reaches the engine and fails later as a numerical
// error, or as an error that names another field.
#pragma once

namespace irme {

struct ValueRange {
  double min;
  double max;
  const char* text;  // for messages: "between 1 kPa and 1e13 Pa"
  bool contains(double v) const { return v >= min && v <= max; }
};

// Elastic modulus of a layer (Pa): from soft clay to well above steel.
inline constexpr ValueRange kModulusRange_Pa{1e3, 1e13, "between 1 kPa and 1e13 Pa"};
// Loading frequency of a laboratory test (Hz) and loading time (s).
inline constexpr ValueRange kFrequencyRange_Hz{1e-6, 1e6, "between 1e-6 Hz and 1e6 Hz"};
inline constexpr ValueRange kLoadingTimeRange_s{1e-9, 1e9, "between 1e-9 s and 1e9 s"};
// Strain of a laboratory beam or a computed response (microstrain).
inline constexpr ValueRange kStrainRange_microstrain{1e-3, 1e6, "between 0.001 and 1e6 microstrain"};
// Temperature of asphalt (°C).
inline constexpr ValueRange kTemperatureRange_C{-100.0, 300.0, "between -100 C and 300 C"};
// Temperature in a pavement in service (°C), wherever one is given (surface and depth tables,
// HVS constants and daily cycles): beyond it a value is a unit or column mistake.
inline constexpr ValueRange kPavementTemperatureRange_C{-100.0, 100.0, "between -100 C and 100 C"};
// Thickness of a finite pavement layer (m), in every file kind (io::layer_thickness): from a 1 mm
// surface treatment to 100 m, far beyond any real layer. Above, a value is a unit mistake (a
// thickness of 1e8 m made `irme design` allocate sublayers and depths without bound); below 1 mm
// the response at the layer's bottom metres from a tyre is too costly to evaluate.
// A design's multiplicative factors on a law's own scale: an asphalt layer's modulus_factor (on the
// master curve) and the shift factor φ (on the fatigue life). Beyond two orders of magnitude a
// value is no longer a correction (modulus_factor 1e-9 made a 0.6 Pa asphalt and a 2.7e11 mm rut).
inline constexpr ValueRange kDesignFactorRange{0.01, 100.0, "between 0.01 and 100"};
inline constexpr ValueRange kLayerThicknessRange_m{1e-3, 100.0, "between 1 mm and 100 m"};

}  // namespace irme
