#include "mesh/SegmentClipping.h"

#include <algorithm>

#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/intersections.h>

namespace penumbra {

std::vector<ExactSegment2> clipSegmentToPolygon(const ExactPoint2& a, const ExactPoint2& b,
                                                const std::vector<ExactPoint2>& outline) {
  std::vector<ExactSegment2> pieces;
  if (samePoint(a, b) || outline.size() < 3) return pieces;

  const ExactKernel::Vector_2 ab = b - a;
  const ExactFT length2 = ab.squared_length();
  const auto parameter = [&](const ExactPoint2& p) { return ((p - a) * ab) / length2; };

  // Every point where the segment meets the outline splits it; between two
  // consecutive splits a piece is wholly inside, on, or outside the polygon.
  std::vector<ExactFT> ts{ExactFT(0), ExactFT(1)};
  const ExactSegment2 segment(a, b);
  const std::size_t n = outline.size();
  for (std::size_t i = 0; i < n; ++i) {
    const ExactSegment2 side(outline[i], outline[(i + 1) % n]);
    if (side.is_degenerate()) continue;
    const auto hit = CGAL::intersection(segment, side);
    if (!hit) continue;
    if (const ExactPoint2* p = boost::get<ExactPoint2>(&*hit)) {
      ts.push_back(parameter(*p));
    } else if (const ExactSegment2* s = boost::get<ExactSegment2>(&*hit)) {
      ts.push_back(parameter(s->source()));
      ts.push_back(parameter(s->target()));
    }
  }
  std::sort(ts.begin(), ts.end());
  ts.erase(std::unique(ts.begin(), ts.end()), ts.end());

  const auto at = [&](const ExactFT& t) {
    if (t == 0) return a;
    if (t == 1) return b;
    return a + ab * t;
  };
  bool open = false;
  ExactFT start(0);
  for (std::size_t k = 0; k + 1 < ts.size(); ++k) {
    const ExactPoint2 middle = a + ab * ((ts[k] + ts[k + 1]) / 2);
    const bool inside = CGAL::bounded_side_2(outline.begin(), outline.end(), middle,
                                             ExactKernel()) != CGAL::ON_UNBOUNDED_SIDE;
    if (inside && !open) {
      start = ts[k];
      open = true;
    } else if (!inside && open) {
      pieces.emplace_back(at(start), at(ts[k]));
      open = false;
    }
  }
  if (open) pieces.emplace_back(at(start), at(ts.back()));
  return pieces;
}

}  // namespace penumbra
