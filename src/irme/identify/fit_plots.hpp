// irme/identify/fit_plots.hpp — the identification plots of the seed paper (SVG).
//
// master_curve_plot: modulus (MPa) against reduced time (s), both log10: the fitted master
// curve as a line and the measured points shifted onto it (reduced time with the fitted aT),
// one marker series per test temperature (seed paper Fig 3).
// fatigue_plot: stiffness ratio E/Ei against load cycles (log10): measured markers and the
// fitted curve per beam in the same colour, and the cutoff as a dashed line (Figs 4–5).
#pragma once

#include <string>

#include "irme/identify/fatigue_fit.hpp"
#include "irme/identify/lab_data.hpp"
#include "irme/identify/master_curve_fit.hpp"
#include "irme/report/svg_plot.hpp"

namespace irme::identify {

report::Plot master_curve_plot(const materials::MasterCurve& curve, const FrequencySweep& sweep,
                               const std::string& title);
report::Plot fatigue_plot(const FatigueFitSummary& fit, const std::string& title);

}  // namespace irme::identify
