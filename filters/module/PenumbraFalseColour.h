#pragma once
// False-colour pictures of sampled values (sensor grids), written headless:
// vtkImageData -> vtkImageMapToColors (vtkLookupTable) -> vtkPNGWriter, with
// no render window.

#include <array>
#include <string>
#include <vector>

#include "penumbraFiltersModule.h"  // For export macro

namespace penumbra {

/// The colour ramp of writeFalseColourPNG at t in [0, 1] (clamped): Google's
/// Turbo (its published polynomial fit), a perceptually smooth
/// near-black -> blue -> cyan -> green -> yellow -> red ramp, RGB in [0, 1].
PENUMBRAFILTERS_EXPORT std::array<double, 3> falseColourRamp(double t);

/// Writes a `width` x `height` grid of `values` (row-major, row 0 at the
/// bottom of the picture so that a plan view with v up reads as seen from
/// above; NaN = no data, drawn light grey) as an RGB PNG coloured by
/// falseColourRamp over [vmin, vmax] (values outside are clamped). Each cell
/// becomes an s x s block of pixels, s the least integer making the long side
/// at least `minLongSide` pixels (nearest-neighbour, so cells stay visible).
/// The PNG carries the text keys "Penumbra:range" ("vmin vmax") and
/// "Penumbra:colormap". Throws std::invalid_argument on inconsistent sizes or
/// a range with vmin > vmax or not finite, std::runtime_error when the file
/// cannot be written (the message names the path).
PENUMBRAFILTERS_EXPORT void writeFalseColourPNG(const std::string& path, int width, int height,
                                                const std::vector<double>& values, double vmin,
                                                double vmax, int minLongSide = 400);

}  // namespace penumbra
