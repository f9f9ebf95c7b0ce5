#pragma once
// Where the camera stands for each --view, so that the data fills the
// picture: the eight corners of the data's bounding box are fitted into the
// viewport exactly (not its bounding sphere, which leaves a room small).

#include <array>
#include <optional>

#include "RenderOptions.h"

namespace penumbra::render {

using Vec3 = std::array<double, 3>;
/// xmin, xmax, ymin, ymax, zmin, zmax.
using Bounds = std::array<double, 6>;

struct CameraPose {
  Vec3 position{}, focalPoint{}, viewUp{};
  bool parallel = false;
  double parallelScale = 1.0;  ///< half the viewport height in world units (parallel)
  double viewAngle = 30.0;     ///< vertical, degrees (perspective)

  /// Unit vector from the camera towards the focal point.
  Vec3 direction() const;
};

/// - top: parallel projection straight down (-z), +y up in the picture;
/// - perspective: from `azimuth` (default 225: the -x,-y corner; measured
///   from +x towards +y, the direction from the data's centre towards the
///   camera) and `elevation` degrees above the horizon (default 55), so an
///   indoor room is seen from above one corner;
/// - front: from azimuth 270 (the -y side), elevation 0 unless given.
/// `aspect` is the viewport's width over its height.
CameraPose frameCamera(View view, const Bounds& bounds, double aspect,
                       std::optional<double> azimuthDegrees,
                       std::optional<double> elevationDegrees);

}  // namespace penumbra::render
