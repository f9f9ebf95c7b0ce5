#pragma once
// The picture itself: the mesh's triangles coloured by irradiance, the
// discontinuity edges drawn over them coloured by event type, the lights'
// outlines, a scalar bar and a legend in a panel on the right; rendered
// off screen (an X display is still needed) and written as a PNG under a
// temporary name, renamed at the end.

#include <cstddef>

#include "RenderOptions.h"

namespace penumbra::render {

struct PictureSummary {
  std::size_t polygons = 0, polygonsShown = 0;
  std::size_t triangles = 0, trianglesShown = 0;
  std::size_t edges = 0, edgesShown = 0;
  // When irradiance is shown:
  IrradianceRange range;      ///< of the colour scale
  IrradianceRange dataRange;  ///< of the finite values drawn
  bool clamped = false;       ///< some values lie outside the scale (--range)
  std::size_t nonFinite = 0;  ///< drawn triangle corners without a finite value
};

/// Throws InputError or UsageError; writes nothing then.
PictureSummary renderPicture(const RenderOptions& options);

}  // namespace penumbra::render
