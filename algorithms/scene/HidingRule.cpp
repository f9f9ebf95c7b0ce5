#include "scene/HidingRule.h"

namespace penumbra {

bool hidesNothingOf(const ScenePolygon& occluder, const ScenePolygon& receiver, double sceneSize) {
  const double slack = kHidingSlack * sceneSize;
  for (const Vec3& v : occluder.vertices)
    if (dot(receiver.normal, v - receiver.centroid) > slack) return false;
  return true;
}

HidingExemption hidingExemptionOf(const FrameGeometry& frame, double sceneSize) {
  return [&frame, sceneSize](int occluderId, int receiverId) {
    return hidesNothingOf(frame.polygons[static_cast<std::size_t>(occluderId)],
                          frame.polygons[static_cast<std::size_t>(receiverId)], sceneSize);
  };
}

}  // namespace penumbra
