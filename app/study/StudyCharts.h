#pragma once
// The accuracy study drawn with VTK's charts: error against time per frame
// on log–log axes, one series per method (its parameters joined by a line),
// the Pareto front as a dashed black line. Shared by penumbra-batch study
// (PNG files) and the app's accuracy panel (a live chart).

#include <string>
#include <vector>

#include <vtkSmartPointer.h>

#include "study/StudySummary.h"

class vtkChartXY;

namespace penumbra::charts {

/// Errors below this are drawn at it (log axes cannot show 0; the exact
/// methods' errors are rounding, about 1e-15).
constexpr double kErrorFloor = 1e-16;

/// Fills `chart` (cleared first) with the summaries of `pointSet`, errors by
/// `statistic` ("max", "mean" or "p99"), titled `title`.
void fillErrorTimeChart(vtkChartXY* chart, const std::vector<study::MethodSummary>& summaries,
                        const std::string& pointSet, const std::string& statistic, const std::string& title);

/// Renders `chart` offscreen at width x height and writes it as a PNG. Needs
/// an X display (Debian's VTK renders through X); throws std::runtime_error
/// naming the path when it cannot render or write.
void writeChartPNG(vtkChartXY* chart, const std::string& path, int width, int height);

}  // namespace penumbra::charts
