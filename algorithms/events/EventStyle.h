#pragma once
// How pictures show each contract EventType 0..6: a legend label and an RGB
// colour (0..1), shared by penumbra-render and the app so their pictures read
// the same. The colours stay clear of the irradiance ramps. Header-only.

#include <array>

namespace penumbra {

struct EventStyle {
  const char* label;
  std::array<double, 3> colour;
};

inline const std::array<EventStyle, 7>& eventStyles() {
  static const std::array<EventStyle, 7> styles{{
      {"polygon boundary", {0.55, 0.55, 0.58}},
      {"EV, vertex on a light", {0.00, 0.85, 1.00}},
      {"EV, edge on a light", {0.25, 1.00, 0.30}},
      {"EV, non-emitter", {1.00, 1.00, 1.00}},
      {"EEE, with a light edge", {0.45, 0.55, 1.00}},
      {"EEE, three occluder edges", {1.00, 0.45, 0.95}},
      {"contact (D0)", {0.60, 1.00, 0.85}},
  }};
  return styles;
}

}  // namespace penumbra
