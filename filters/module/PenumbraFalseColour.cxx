#include "PenumbraFalseColour.h"

#include "PenumbraVTKErrorCapture.h"

#include "vtkDoubleArray.h"
#include "vtkErrorCode.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkImageMapToColors.h"
#include "vtkLookupTable.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace penumbra {

std::array<double, 3> falseColourRamp(double t) {
  // Polynomial fit of Turbo (A. Mikhailov, Google, 2019; fit by R. Du).
  const double x = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0);
  auto poly = [x](double c0, double c1, double c2, double c3, double c4, double c5) {
    return std::clamp(c0 + x * (c1 + x * (c2 + x * (c3 + x * (c4 + x * c5)))), 0.0, 1.0);
  };
  return {poly(0.13572138, 4.61539260, -42.66032258, 132.13108234, -152.94239396, 59.28637943),
          poly(0.09140261, 2.19418839, 4.84296658, -14.18503333, 4.27729857, 2.82956604),
          poly(0.10667330, 12.64194608, -60.58204836, 110.36276771, -89.90310912, 27.34824973)};
}

void writeFalseColourPNG(const std::string& path, int width, int height,
                         const std::vector<double>& values, double vmin, double vmax,
                         int minLongSide) {
  if (width <= 0 || height <= 0)
    throw std::invalid_argument(path + ": false-colour image needs a positive size");
  if (values.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height))
    throw std::invalid_argument(path + ": false-colour image has " +
                                std::to_string(values.size()) + " values for " +
                                std::to_string(width) + " x " + std::to_string(height) +
                                " cells");
  if (!std::isfinite(vmin) || !std::isfinite(vmax) || vmin > vmax)
    throw std::invalid_argument(path + ": false-colour range must be finite with min <= max");

  const int longSide = std::max(width, height);
  const int scale = std::max(1, (std::max(minLongSide, 1) + longSide - 1) / longSide);
  const int pixelsX = width * scale;
  const int pixelsY = height * scale;

  vtkNew<vtkDoubleArray> scalars;
  scalars->SetName("values");
  scalars->SetNumberOfValues(static_cast<vtkIdType>(pixelsX) * pixelsY);
  for (int py = 0; py < pixelsY; ++py)
    for (int px = 0; px < pixelsX; ++px)
      scalars->SetValue(static_cast<vtkIdType>(py) * pixelsX + px,
                        values[static_cast<std::size_t>(py / scale) * width + px / scale]);

  vtkNew<vtkImageData> image;
  image->SetDimensions(pixelsX, pixelsY, 1);
  image->GetPointData()->SetScalars(scalars);

  // A flat field still needs a non-empty range; it then shows the low colour.
  double hi = vmax;
  if (!(hi > vmin)) hi = vmin + std::max(1.0, std::abs(vmin)) * 1e-9;

  constexpr int tableSize = 256;
  vtkNew<vtkLookupTable> table;
  table->SetNumberOfTableValues(tableSize);
  table->SetTableRange(vmin, hi);
  for (int i = 0; i < tableSize; ++i) {
    const auto rgb = falseColourRamp(static_cast<double>(i) / (tableSize - 1));
    table->SetTableValue(i, rgb[0], rgb[1], rgb[2], 1.0);
  }
  table->SetNanColor(0.85, 0.85, 0.85, 1.0);
  table->UseBelowRangeColorOff();
  table->UseAboveRangeColorOff();

  vtkNew<vtkImageMapToColors> map;
  map->SetInputData(image);
  map->SetLookupTable(table);
  map->SetOutputFormatToRGB();
  map->SetNaNColor(217, 217, 217, 255);

  char range[64];
  std::snprintf(range, sizeof range, "%.17g %.17g", vmin, vmax);

  detail::VTKErrorCapture capture;
  vtkNew<vtkPNGWriter> writer;
  capture.watch(map);
  capture.watch(map->GetExecutive());
  capture.watch(writer);
  capture.watch(writer->GetExecutive());
  writer->SetInputConnection(map->GetOutputPort());
  writer->SetFileName(path.c_str());
  writer->AddText("Penumbra:range", range);
  writer->AddText("Penumbra:colormap", "turbo");
  writer->Write();
  if (capture.hasError() || writer->GetErrorCode() != vtkErrorCode::NoError) {
    std::string reason = capture.reason();
    if (reason.empty()) reason = vtkErrorCode::GetStringFromErrorCode(writer->GetErrorCode());
    throw std::runtime_error(path + ": cannot write PNG: " + reason);
  }
}

}  // namespace penumbra
