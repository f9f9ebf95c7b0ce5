#pragma once
// Sensor points for `penumbra-batch probe` (contract §2): reading the points
// CSV, checking each point lies on its polygon, writing the result CSV.

#include <ostream>
#include <string>
#include <vector>

#include "geometry/Vec3.h"
#include "scene/Scene.h"

namespace penumbra {

struct ProbePoint {
  Vec3 position;
  int polygonId = -1;
  int row = 0;  ///< 1 = the first line after the header
};

/// Reads `x,y,z,polygon_id` rows (fields trimmed of spaces, tabs and \r;
/// blank lines skipped but counted). Throws PointsError `FILE: row N: REASON`
/// (or `FILE: REASON` for the file and its header). Ids are range-checked by
/// validateProbePoints.
std::vector<ProbePoint> readProbePoints(const std::string& path);

/// Refuses (PointsError naming the row and the distance) a point farther than
/// 1e-6·sceneSize from its polygon's plane or from the closed polygon, or
/// whose polygon_id is not a polygon of `frame`.
void validateProbePoints(const std::vector<ProbePoint>& points, const FrameGeometry& frame,
                         double sceneSize, const std::string& path);

/// Distance in 3D from `p` to the closed polygon region (0 on or inside it).
double distanceToPolygon(const Vec3& p, const ScenePolygon& polygon);

/// Header `x,y,z,polygon_id,irradiance`, every number with 17 significant
/// digits (round-trips a double), independent of the C locale.
void writeProbeResults(std::ostream& out, const std::vector<ProbePoint>& points,
                       const std::vector<double>& irradiance);

}  // namespace penumbra
