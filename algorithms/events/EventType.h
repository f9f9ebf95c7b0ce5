#pragma once
// The kinds of discontinuity-mesh edge, numbered as the contract's
// `EventType` cell data (shared/scene-format.md §2).

#include <cstdint>

namespace penumbra {

enum class EventType : std::int32_t {
  PolygonBoundary = 0,   ///< the receiver's own outline
  EvLightVertex = 1,     ///< EV: vertex on the light, edge on an occluder
  EvLightEdge = 2,       ///< EV: edge on the light, vertex on an occluder
  EvNonEmitter = 3,      ///< EV: occluder vertex × occluder edge, plane cuts the light
  EeeLightEdge = 4,      ///< EEE: one light edge, two occluder edges
  EeeOccluders = 5,      ///< EEE: three occluder edges
  Contact = 6,           ///< D0: an occluder touching the receiver
};

inline const char* eventTypeName(EventType type) {
  switch (type) {
    case EventType::PolygonBoundary: return "boundary";
    case EventType::EvLightVertex: return "EV (light vertex)";
    case EventType::EvLightEdge: return "EV (light edge)";
    case EventType::EvNonEmitter: return "EV (non-emitter)";
    case EventType::EeeLightEdge: return "EEE (light edge)";
    case EventType::EeeOccluders: return "EEE (occluders)";
    case EventType::Contact: return "contact (D0)";
  }
  return "unknown";
}

}  // namespace penumbra
