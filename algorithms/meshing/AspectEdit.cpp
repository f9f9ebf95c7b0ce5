#include "meshing/AspectEdit.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <limits>
#include <map>
#include <set>

#include "geometry/Kernel.h"
#include "geometry/PlaneChart.h"
#include "irradiance/AspectEvaluation.h"
#include "scene/HidingRule.h"
#include "scene/PolygonPlane.h"

namespace penumbra {

namespace {

using Label = RegionVertexLabel;
using Kind = RegionVertexLabel::Kind;

/// Below this |sine| two lines of the local picture count as parallel (or a
/// line as through a point): the picture is then not trusted.
constexpr double kSmallestSine = 1e-9;

struct P2 {
  double x = 0, y = 0;
};
P2 operator+(P2 a, P2 b) { return {a.x + b.x, a.y + b.y}; }
P2 operator-(P2 a, P2 b) { return {a.x - b.x, a.y - b.y}; }
P2 operator*(P2 a, double s) { return {a.x * s, a.y * s}; }
double dot2(P2 a, P2 b) { return a.x * b.x + a.y * b.y; }
double cross2(P2 a, P2 b) { return a.x * b.y - a.y * b.x; }
double length2(P2 a) { return std::hypot(a.x, a.y); }
/// `a` turned a quarter turn counter-clockwise.
P2 perp(P2 a) { return {-a.y, a.x}; }

/// A line of the light plane a label can name: a light edge (k from vertex k
/// to k+1), the horizon (the receiver's plane), or an occluder edge's image.
struct Carrier {
  static constexpr int kOccluder = -1, kHorizon = -2;
  int lightEdge = kOccluder;
  std::vector<Vec3> edge;  ///< an occluder edge's sorted endpoints, as labels name it
  bool operator==(const Carrier& o) const { return lightEdge == o.lightEdge && edge == o.edge; }
  bool operator<(const Carrier& o) const {
    return lightEdge != o.lightEdge ? lightEdge < o.lightEdge : edge < o.edge;
  }
};

Carrier lightCarrier(int k) { return {k, {}}; }
Carrier occluderCarrier(const Vec3& a, const Vec3& b) {
  return {Carrier::kOccluder, a < b ? std::vector<Vec3>{a, b} : std::vector<Vec3>{b, a}};
}

/// How a crossing label names two occluder edges: their keys in order.
std::vector<Vec3> crossingFeatures(const Carrier& a, const Carrier& b) {
  const bool inOrder = a.edge < b.edge;
  std::vector<Vec3> features = inOrder ? a.edge : b.edge;
  const std::vector<Vec3>& second = inOrder ? b.edge : a.edge;
  features.insert(features.end(), second.begin(), second.end());
  return features;
}

/// The light plane's chart: origin at the light's centroid, turned so that
/// outer loops turn counter-clockwise as the reference's do (in its own
/// chart, which drops an axis and may mirror): the visible region lies left
/// of every boundary piece.
struct Chart {
  Vec3 origin, u, w, n;
  P2 of(const Vec3& q) const {
    const Vec3 d = q - origin;
    return {dot(d, u), dot(d, w)};
  }
  Vec3 lift(P2 y) const { return origin + u * y.x + w * y.y; }
};

/// `mirrored`: outer loops turn clockwise about the light's normal.
Chart chartOf(const Light& light, bool mirrored) {
  const PolygonPlane plane = polygonPlane(light.polygon);
  Chart c;
  c.origin = plane.centroid;
  c.n = plane.normal;
  c.u = normalized(light.polygon[1] - light.polygon[0]);
  c.w = cross(c.n, c.u) * (mirrored ? -1.0 : 1.0);
  return c;
}

/// Twice the signed area of a loop in the chart.
double signedArea(const std::vector<Vec3>& loop, const Chart& chart);

/// Whether the aspect's outer loops turn clockwise about the light's normal:
/// from its loops where it has any, else from the reference's chart.
bool mirroredLoops(const VisibleRegion& aspect, const Light& light) {
  const Chart plain = chartOf(light, false);
  for (const RegionLoop& loop : aspect.loops) {
    const double area = signedArea(loop.vertices, plain);
    if (area != 0) return (area < 0) != loop.hole;
  }
  const PolygonPlane plane = polygonPlane(light.polygon);
  return !PlaneChart(plane.normal, plane.centroid).preservesOrientation();
}

/// A line of the chart, g·y + h = 0 with |g| = 1, and the sign its value has
/// on the blocked side (outside the light, or the occluder's side).
struct SidedLine {
  P2 g;
  double h = 0;
  int bad = 0;
};

/// The chart line of the plane through x, a and b (its image from x), with
/// `planeNormal` set to cross(a − x, b − x), whose sign at a point of the
/// light plane is the line's.
std::optional<SidedLine> lineSeenFrom(const Chart& c, const Vec3& x, const Vec3& a, const Vec3& b, Vec3& planeNormal) {
  planeNormal = cross(a - x, b - x);
  const P2 g{dot(planeNormal, c.u), dot(planeNormal, c.w)};
  const double size = length2(g);
  if (!(size > kSmallestSine * norm(planeNormal))) return std::nullopt;  // the plane nearly the light's
  SidedLine line;
  line.g = g * (1 / size);
  line.h = dot(planeNormal, c.origin - x) / size;
  return line;
}

/// Where two chart lines meet; nothing where they are nearly parallel.
std::optional<P2> meetLines(const SidedLine& a, const SidedLine& b) {
  const double det = cross2(a.g, b.g);
  if (!(std::fabs(det) > kSmallestSine)) return std::nullopt;
  return P2{(-a.h * b.g.y + b.h * a.g.y) / det, (-b.h * a.g.x + a.h * b.g.x) / det};
}

/// Where the ray from x through q meets the light plane.
std::optional<P2> projected(const Chart& c, const Vec3& x, const Vec3& q) {
  const Vec3 d = q - x;
  const double along = dot(c.n, d);  // negative: towards the light
  if (!(along < -kSmallestSine * norm(d))) return std::nullopt;
  return c.of(x + d * (dot(c.n, c.origin - x) / along));
}

/// The feature the event moves across a line, and the lines of the local
/// picture: c1, c2 through P (rays along edges ending there, or whole lines
/// crossing there) and L. Built at one point of a face.
struct LocalPicture {
  enum class Point { LightVertex, OccluderVertex, Crossing } point = Point::LightVertex;
  Label label;                    ///< the point feature's region label
  std::array<Carrier, 3> carriers;  ///< c1, c2, L
  std::array<SidedLine, 3> lines;
  std::array<P2, 2> rays;         ///< c1's, c2's direction away from P (rays); along the line otherwise
  bool lIsLightEdge = false;
  P2 p;                           ///< P in the chart
  int side = 0;                   ///< the sign of L's value at P
};

using Refusal = AspectEditRefusal;

struct PictureOrRefusal {
  std::optional<LocalPicture> picture;
  Refusal refusal = Refusal::None;
};

/// An occluder edge parallel to a light edge: their common plane holds
/// every EV surface of E's ends with e and of e's ends with E, one event.
/// Seen from either side of it, e's image runs parallel to E's line, and
/// crossing it moves the image across that line (a line passing a line).
/// The plane also holds the EEE surfaces of E, e and an edge f of another
/// outline whose image crosses the strip (lines through f's point on the
/// plane): where f's outline covers the strip beyond that point, the
/// stretch that changes ends at f's image.
struct StripEvent {
  int lightEdge = -1;
  int occluderEdge = -1;
  std::vector<int> crossingEdges;  ///< the f of the EEE surfaces among the events
};

/// What closes a strip's stretch at one end.
enum class StripEnd {
  LightVertex,     ///< E's end: the light's next edge
  OccluderVertex,  ///< e's end: the outline's other edge there
  Crossing,        ///< f's image, another outline covering the strip beyond it
};

/// The local picture of a strip event at one point: the two parallel lines
/// along the stretch where both are (E between its vertices, e's image
/// between its ends' images), closed at either end by the line through the
/// inner end feature: the light's next edge at a light vertex, the other
/// outline edge at an occluder vertex. Coordinates: t along E's line from
/// the strip's start to its end, s across it (E's g).
struct StripPicture {
  std::array<SidedLine, 4> lines;  ///< E's line, e's image, the lines at the start and at the end
  std::array<Carrier, 4> carriers;
  std::array<P2, 4> forward;       ///< each line's direction to its far exit
  std::array<StripEnd, 2> ends{};  ///< what closes the start (the end)
  std::array<int, 2> endFeature{};  ///< its light vertex, topology vertex or edge f
  std::array<Label, 2> endLabels;
  P2 along, across;
  double start = 0, end = 0;  ///< the strip's ends along t
  double reach = 0;           ///< how far the picture extends past them along t
  double offset = 0;          ///< e's image's s minus E's line's s, at the point
  double pictureOffset = 0;   ///< |e's image's s − E's line's s| in the picture (at most |offset|)
  double lightS = 0;          ///< E's line's s
  std::array<P2, 4> quad;     ///< e ∩ start line, E ∩ start line, E ∩ end line, e ∩ end line, at the point
};

class PictureBuilder {
 public:
  PictureBuilder(const Light& light, const FrameGeometry& frame, const SceneTopology& topology, bool mirrored)
      : light_(light), frame_(frame), topology_(topology), chart_(chartOf(light, mirrored)) {}

  const Chart& chart() const { return chart_; }

  PictureOrRefusal build(const DiscontinuitySurface& event, const Vec3& x) const {
    const SurfaceGenerators& g = event.generators;
    if (event.receiverPlane >= 0 || g.cutPolygon >= 0) return refuse(Refusal::EventKind);
    LocalPicture pic;
    bool ok = false;
    const auto nVertices = g.vertices.size(), nEdges = g.edges.size();
    switch (event.type) {
      case EventType::EvLightVertex:
        ok = g.lightVertex >= 0 && g.lightEdge < 0 && nVertices == 0 && nEdges == 1 &&
             lightVertexPoint(pic, g.lightVertex, x) && occluderL(pic, g.edges[0], x);
        break;
      case EventType::EvLightEdge:
        ok = g.lightEdge >= 0 && g.lightVertex < 0 && nVertices == 1 && nEdges == 0 &&
             occluderVertexPoint(pic, g.vertices[0], x) && lightEdgeL(pic, g.lightEdge, x);
        break;
      case EventType::EvNonEmitter:
        ok = g.lightEdge < 0 && g.lightVertex < 0 && nVertices == 1 && nEdges == 1 &&
             occluderVertexPoint(pic, g.vertices[0], x) && occluderL(pic, g.edges[0], x);
        break;
      case EventType::EeeLightEdge:
        ok = g.lightEdge >= 0 && g.lightVertex < 0 && nVertices == 0 && nEdges == 2 &&
             crossingPoint(pic, g.edges[0], g.edges[1], x) && lightEdgeL(pic, g.lightEdge, x);
        break;
      case EventType::EeeOccluders:
        ok = g.lightEdge < 0 && g.lightVertex < 0 && nVertices == 0 && nEdges == 3 &&
             crossingPoint(pic, g.edges[0], g.edges[1], x) && occluderL(pic, g.edges[2], x);
        break;
      default:
        return refuse(Refusal::EventKind);
    }
    if (!ok) return refuse(Refusal::Degenerate);
    const SidedLine& l = pic.lines[2];
    const double value = dot2(l.g, pic.p) + l.h;
    // P on L to within rounding of the picture's size: no side to trust.
    if (!(std::fabs(value) > 1e-12 * (length2(pic.p) + std::fabs(l.h) + 1))) return refuse(Refusal::Degenerate);
    pic.side = value > 0 ? 1 : -1;
    return {std::move(pic), Refusal::None};
  }

  /// The strip picture at x; nothing where it is degenerate there (e not an
  /// outline edge, an end feature at the other line's end, a reflex corner,
  /// the lines' order along the strip not that of the picture, other
  /// features of the light or of e's outline within it).
  std::optional<StripPicture> strip(const StripEvent& event, const Vec3& x) const {
    const int n = static_cast<int>(light_.polygon.size());
    const int k = event.lightEdge;
    StripPicture pic;
    const std::optional<SidedLine> lightLine = lightEdgeLine(k, x), image = occluderEdgeLine(event.occluderEdge, x);
    if (!lightLine || !image) return std::nullopt;
    if (!(std::fabs(cross2(lightLine->g, image->g)) < kSmallestSine)) return std::nullopt;
    pic.lines[0] = *lightLine;
    pic.lines[1] = *image;
    pic.carriers[0] = lightCarrier(k);
    pic.carriers[1] = carrierOf(event.occluderEdge);
    pic.across = lightLine->g;
    pic.along = perp(pic.across);
    const double sigma = dot2(image->g, pic.across) > 0 ? 1.0 : -1.0;
    pic.lightS = -lightLine->h;
    pic.offset = -sigma * image->h - pic.lightS;

    // The candidates for each end along t, each with its feature: E's and
    // e's ends, and the images of the f crossing E's line, closing the start
    // or the end by the way f's outline covers.
    struct End {
      double t;
      StripEnd kind;
      int index;  // light vertex, topology vertex or edge f
    };
    auto lightVertex = [&](int v) { return light_.polygon[static_cast<std::size_t>(v % n)]; };
    // The light's edge at vertex v (an end of edge k) other than k.
    auto otherLightEdge = [&](int v) { return v == k ? (k + n - 1) % n : (k + 1) % n; };
    std::array<End, 2> lightSpan{{{dot2(pic.along, chart_.of(lightVertex(k))), StripEnd::LightVertex, k},
                                  {dot2(pic.along, chart_.of(lightVertex(k + 1))), StripEnd::LightVertex, (k + 1) % n}}};
    const TopologyEdge& e = topology_.edges()[static_cast<std::size_t>(event.occluderEdge)];
    std::array<End, 2> occluderSpan;
    for (int i = 0; i < 2; ++i) {
      const int w = i == 0 ? e.v0 : e.v1;
      const std::optional<P2> q = projected(chart_, x, position(w));
      if (!q) return std::nullopt;
      occluderSpan[static_cast<std::size_t>(i)] = {dot2(pic.along, *q), StripEnd::OccluderVertex, w};
    }
    for (std::array<End, 2>* span : {&lightSpan, &occluderSpan})
      if ((*span)[0].t > (*span)[1].t) std::swap((*span)[0], (*span)[1]);
    std::array<std::vector<End>, 2> candidates{{{lightSpan[0], occluderSpan[0]}, {lightSpan[1], occluderSpan[1]}}};
    std::map<int, SidedLine> crossingLines;
    for (int f : event.crossingEdges) {
      const std::optional<SidedLine> line = occluderEdgeLine(f, x);
      if (!line) return std::nullopt;
      const double rate = dot2(line->g, pic.along);
      if (!(std::fabs(rate) > kSmallestSine)) return std::nullopt;
      const std::optional<P2> q = meetLines(*lightLine, *line);
      if (!q) return std::nullopt;
      candidates[rate * line->bad > 0 ? 1 : 0].push_back({dot2(pic.along, *q), StripEnd::Crossing, f});
      crossingLines.emplace(f, *line);
    }
    // Start candidates innermost (largest t) first, end candidates smallest first.
    std::sort(candidates[0].begin(), candidates[0].end(), [](const End& a, const End& b) { return a.t > b.t; });
    std::sort(candidates[1].begin(), candidates[1].end(), [](const End& a, const End& b) { return a.t < b.t; });
    const std::array<End, 2> inner{candidates[0][0], candidates[1][0]};
    pic.start = inner[0].t;
    pic.end = inner[1].t;
    const double length = pic.end - pic.start;
    if (!(length > 0)) return std::nullopt;
    pic.reach = 0.45 * std::min({length, inner[0].t - candidates[0][1].t, candidates[1][1].t - inner[1].t});
    if (!(pic.reach > 1e-6 * length)) return std::nullopt;  // ends nearly together: another event
    if (!(std::fabs(pic.offset) > 1e-9 * length)) return std::nullopt;

    // The lines through the inner ends.
    std::vector<Vec3> farEnds;  // the inner end lines' other ends (occluder)
    std::array<std::optional<P2>, 2> lightFarEnds;
    double steepest = 1;  // the largest |cot| of an end line's angle with the strip
    for (std::size_t i = 0; i < 2; ++i) {
      const End& end = inner[i];
      const std::size_t slot = 2 + i;
      pic.ends[i] = end.kind;
      pic.endFeature[i] = end.index;
      Label& label = pic.endLabels[i];
      if (end.kind == StripEnd::Crossing) {
        // f's image runs through the picture: both its ends clear of it.
        pic.lines[slot] = crossingLines.at(end.index);
        pic.carriers[slot] = carrierOf(end.index);
        const TopologyEdge& f = topology_.edges()[static_cast<std::size_t>(end.index)];
        farEnds.push_back(position(f.v0));
        farEnds.push_back(position(f.v1));
      } else if (end.kind == StripEnd::LightVertex) {
        const int other = otherLightEdge(end.index);
        const std::optional<SidedLine> line = lightEdgeLine(other, x);
        if (!line) return std::nullopt;
        pic.lines[slot] = *line;
        pic.carriers[slot] = lightCarrier(other);
        label.kind = Kind::LightVertex;
        label.a = end.index;
        lightFarEnds[i] = chart_.of(lightVertex(end.index == k ? other : other + 1));
      } else {
        const std::optional<OutlineCorner> corner = outlineCorner(end.index, event.occluderEdge, x, pic.along * (i == 0 ? 1.0 : -1.0));
        if (!corner) return std::nullopt;
        pic.lines[slot] = corner->line;
        pic.carriers[slot] = carrierOf(corner->edge);
        label.kind = Kind::OccluderVertex;
        label.features = {position(end.index)};
        farEnds.push_back(corner->farEnd);
      }
      const SidedLine& line = pic.lines[slot];
      const double alongG = dot2(line.g, pic.along);
      if (!(std::fabs(alongG) > kSmallestSine)) return std::nullopt;
      steepest = std::max(steepest, std::fabs(dot2(line.g, pic.across) / alongG));
      pic.forward[slot] = perp(line.g);
    }
    pic.forward[0] = pic.along;
    pic.forward[1] = pic.along;
    // The picture's width: the end lines cross it within `reach` of their ends.
    pic.pictureOffset = std::min(std::fabs(pic.offset), 0.2 * pic.reach / steepest);

    // The quadrilateral the event changes at x (e's image to E's line along
    // the strip) must be convex with the picture's order of corners.
    const std::array<std::pair<int, int>, 4> corners{{{1, 2}, {0, 2}, {0, 3}, {1, 3}}};
    for (std::size_t c = 0; c < 4; ++c) {
      const std::optional<P2> q = meetLines(pic.lines[static_cast<std::size_t>(corners[c].first)],
                                            pic.lines[static_cast<std::size_t>(corners[c].second)]);
      if (!q) return std::nullopt;
      pic.quad[c] = *q;
    }
    for (std::size_t c = 0; c < 4; ++c) {
      const P2 a = pic.quad[c], b = pic.quad[(c + 1) % 4], d = pic.quad[(c + 2) % 4];
      if (!(cross2(b - a, d - b) * (pic.offset > 0 ? -1 : 1) > 0)) return std::nullopt;
    }
    // Other features of the light and of e's outline: clear of the picture
    // and of the quadrilateral (the outer ends' lines clear of both: their
    // edges then are too).
    // (A far end not towards the light from x: the edge's image is a ray
    // from the corner away to infinity.)
    for (const Vec3& farEnd : farEnds)
      if (const std::optional<P2> q = projected(chart_, x, farEnd); q && touchesStrip(pic, *q)) return std::nullopt;
    for (std::size_t i = 0; i < 2; ++i) {
      if (lightFarEnds[i] && touchesStrip(pic, *lightFarEnds[i])) return std::nullopt;
      for (std::size_t c = 1; c < candidates[i].size(); ++c) {
        const End& outer = candidates[i][c];
        std::optional<SidedLine> outerLine;
        if (outer.kind == StripEnd::LightVertex) {
          outerLine = lightEdgeLine(otherLightEdge(outer.index), x);
        } else if (outer.kind == StripEnd::Crossing) {
          outerLine = crossingLines.at(outer.index);
        } else if (const std::optional<OutlineCorner> corner =
                       outlineCorner(outer.index, event.occluderEdge, x, pic.along * (i == 0 ? 1.0 : -1.0))) {
          outerLine = corner->line;
        }
        if (!outerLine || crossesStrip(pic, *outerLine)) return std::nullopt;
      }
    }
    return pic;
  }

 /// The side of E's line (the sign of the strip picture's offset) e's image
  /// lies on seen from x; nothing where e is no outline edge there or the
  /// image is nearly on the line.
  std::optional<int> stripSide(const StripEvent& event, const Vec3& x) const {
    const std::optional<SidedLine> lightLine = lightEdgeLine(event.lightEdge, x),
                                   image = occluderEdgeLine(event.occluderEdge, x);
    if (!lightLine || !image || !(std::fabs(cross2(lightLine->g, image->g)) < kSmallestSine)) return std::nullopt;
    const double sigma = dot2(image->g, lightLine->g) > 0 ? 1.0 : -1.0;
    const double offset = -sigma * image->h + lightLine->h;
    if (!(std::fabs(offset) > 1e-9 * lightReach())) return std::nullopt;
    return offset > 0 ? 1 : -1;
  }

  /// Whether occluder edge `edge`'s image seen from x lies clearly outside
  /// the light: both ends' images beyond one light edge's line (by a margin
  /// of 1e-9 of the light's size), the light being convex.
  bool imageOutsideLight(int edge, const Vec3& x) const {
    const TopologyEdge& e = topology_.edges()[static_cast<std::size_t>(edge)];
    const std::optional<P2> p = projected(chart_, x, position(e.v0)), q = projected(chart_, x, position(e.v1));
    if (!p || !q) return false;
    const double margin = 1e-9 * lightReach();
    for (std::size_t k = 0; k < light_.polygon.size(); ++k) {
      const std::optional<SidedLine> line = lightEdgeLine(static_cast<int>(k), x);
      if (!line) return false;
      auto beyond = [&](P2 y) { return (dot2(line->g, y) + line->h) * line->bad > margin; };
      if (beyond(*p) && beyond(*q)) return true;
    }
    return false;
  }

 private:
  /// How far the light reaches from the chart's origin (its centroid).
  double lightReach() const {
    double reach = 0;
    for (const Vec3& v : light_.polygon) reach = std::max(reach, length2(chart_.of(v)));
    return reach;
  }

  const Light& light_;
  const FrameGeometry& frame_;
  const SceneTopology& topology_;
  Chart chart_;

  static PictureOrRefusal refuse(Refusal r) { return {std::nullopt, r}; }


  /// The strip picture's rectangle and the quadrilateral at x, as polygons.
  static std::array<std::array<P2, 4>, 2> stripRegions(const StripPicture& pic) {
    const double band = 2 * pic.pictureOffset;
    std::array<P2, 4> rectangle;
    std::size_t c = 0;
    for (double t : {pic.start - pic.reach, pic.end + pic.reach})
      for (double s : {pic.lightS - band, pic.lightS + band}) rectangle[c++] = pic.along * t + pic.across * s;
    std::swap(rectangle[2], rectangle[3]);  // in order around it
    return {rectangle, pic.quad};
  }

  /// Whether chart point y lies in (or nearly in) the picture or the quadrilateral.
  static bool touchesStrip(const StripPicture& pic, P2 y) {
    const double slack = 1e-9 * (pic.end - pic.start);
    for (const std::array<P2, 4>& region : stripRegions(pic)) {
      int signs = 0;
      for (std::size_t c = 0; c < 4; ++c) {
        const double side = cross2(region[(c + 1) % 4] - region[c], y - region[c]) /
                            std::max(length2(region[(c + 1) % 4] - region[c]), slack);
        signs |= side > slack ? 1 : side < -slack ? 2 : 3;
      }
      if (signs != 3) return true;  // never strictly outside a side of it
    }
    return false;
  }

  /// Whether a line meets (or nearly) the picture or the quadrilateral.
  static bool crossesStrip(const StripPicture& pic, const SidedLine& line) {
    const double slack = 1e-9 * (pic.end - pic.start);
    for (const std::array<P2, 4>& region : stripRegions(pic)) {
      int signs = 0;
      for (const P2& corner : region) {
        const double value = dot2(line.g, corner) + line.h;
        if (!(std::fabs(value) > slack)) return true;
        signs |= value > 0 ? 1 : 2;
      }
      if (signs == 3) return true;
    }
    return false;
  }

  /// An occluder vertex's corner of its outline seen from x: the outline
  /// edge there other than `edge`, its image line and its far end.
  struct OutlineCorner {
    int edge = -1;
    SidedLine line;
    Vec3 farEnd;
  };

  /// The corner at occluder vertex w, if w has exactly two outline edges
  /// from x, one of them `edge`, and the corner of its image is convex (the
  /// occluder's side of each edge holds the other edge). `leaving`: the
  /// way `edge`'s image leaves w's.
  std::optional<OutlineCorner> outlineCorner(int w, int edge, const Vec3& x, P2 leaving) const {
    std::vector<int> silhouette;
    for (int f : topology_.vertices()[static_cast<std::size_t>(w)].edges)
      if (topology_.isSilhouette(f, x)) silhouette.push_back(f);
    if (silhouette.size() != 2 || (silhouette[0] != edge && silhouette[1] != edge)) return std::nullopt;
    OutlineCorner corner;
    corner.edge = silhouette[0] == edge ? silhouette[1] : silhouette[0];
    const std::optional<SidedLine> line = occluderEdgeLine(corner.edge, x), image = occluderEdgeLine(edge, x);
    if (!line || !image) return std::nullopt;
    corner.line = *line;
    const TopologyEdge& f = topology_.edges()[static_cast<std::size_t>(corner.edge)];
    const Vec3 pw = position(w);
    corner.farEnd = position(f.v0 == w ? f.v1 : f.v0);
    const std::optional<P2> at = projected(chart_, x, pw), near = projected(chart_, x, pw + (corner.farEnd - pw) * 1e-3);
    if (!at || !near) return std::nullopt;
    const P2 alongF = *near - *at;
    const double fHoldsE = dot2(line->g, leaving) * line->bad;
    const double eHoldsF = dot2(image->g, alongF) * image->bad;
    if (!(fHoldsE > kSmallestSine && eHoldsF > kSmallestSine * length2(alongF))) return std::nullopt;
    return corner;
  }

  Vec3 position(int vertex) const { return topology_.vertices()[static_cast<std::size_t>(vertex)].position; }

  /// The light edge's line, blocked outside the light.
  std::optional<SidedLine> lightEdgeLine(int k, const Vec3& x) const {
    const std::size_t n = light_.polygon.size();
    Vec3 planeNormal;
    std::optional<SidedLine> line =
        lineSeenFrom(chart_, x, light_.polygon[k % n], light_.polygon[(k + 1) % n], planeNormal);
    if (!line || line->h == 0) return std::nullopt;  // the centroid is inside: h ≠ 0
    line->bad = line->h > 0 ? -1 : 1;
    return line;
  }

  /// An occluder edge's image, blocked on its polygons' side; nothing unless
  /// it is a silhouette seen from x with both polygons clearly on one side.
  std::optional<SidedLine> occluderEdgeLine(int edge, const Vec3& x) const {
    const TopologyEdge& e = topology_.edges()[static_cast<std::size_t>(edge)];
    Vec3 planeNormal;
    std::optional<SidedLine> line = lineSeenFrom(chart_, x, position(e.v0), position(e.v1), planeNormal);
    if (!line || !topology_.isSilhouette(edge, x)) return std::nullopt;
    int bad = 0;
    for (int polygonId : e.polygons) {
      const ScenePolygon& polygon = frame_.polygons[static_cast<std::size_t>(polygonId)];
      const int size = topology_.polygonSize(polygonId);
      int i = 0;
      while (i < size && topology_.polygonEdge(polygonId, i) != edge) ++i;
      if (i == size) return std::nullopt;
      const Vec3 along = polygon.vertices[(i + 1) % size] - polygon.vertices[i];
      const Vec3 inward = cross(polygon.normal, along);  // into the polygon (Newell winding)
      const double s = dot(planeNormal, inward);
      if (!(std::fabs(s) > kSmallestSine * norm(planeNormal) * norm(inward))) return std::nullopt;
      const int sign = s > 0 ? 1 : -1;
      if (bad != 0 && sign != bad) return std::nullopt;
      bad = sign;
    }
    if (bad == 0) return std::nullopt;
    line->bad = bad;
    return line;
  }

  Carrier carrierOf(int edge) const {
    const TopologyEdge& e = topology_.edges()[static_cast<std::size_t>(edge)];
    return occluderCarrier(position(e.v0), position(e.v1));
  }

  /// The direction along `line` that points the way `towards` does.
  static std::optional<P2> along(const SidedLine& line, P2 towards) {
    P2 d = perp(line.g);
    const double s = dot2(d, towards);
    if (!(std::fabs(s) > kSmallestSine * length2(towards))) return std::nullopt;
    return s > 0 ? d : d * -1.0;
  }

  bool lightVertexPoint(LocalPicture& pic, int v, const Vec3& x) const {
    const int n = static_cast<int>(light_.polygon.size());
    pic.point = LocalPicture::Point::LightVertex;
    pic.label.kind = Kind::LightVertex;
    pic.label.a = v;
    pic.p = chart_.of(light_.polygon[v]);
    const int before = (v + n - 1) % n;
    for (int i = 0; i < 2; ++i) {
      const int k = i == 0 ? before : v;
      const std::optional<SidedLine> line = lightEdgeLine(k, x);
      if (!line) return false;
      pic.carriers[i] = lightCarrier(k);
      pic.lines[i] = *line;
      const Vec3& other = light_.polygon[i == 0 ? before : (v + 1) % n];
      const std::optional<P2> d = along(*line, chart_.of(other) - pic.p);
      if (!d) return false;
      pic.rays[i] = *d;
    }
    return true;
  }

  bool occluderVertexPoint(LocalPicture& pic, int w, const Vec3& x) const {
    pic.point = LocalPicture::Point::OccluderVertex;
    pic.label.kind = Kind::OccluderVertex;
    const Vec3 pw = position(w);
    pic.label.features = {pw};
    const std::optional<P2> p = projected(chart_, x, pw);
    if (!p) return false;
    pic.p = *p;
    std::vector<int> silhouette;
    for (int e : topology_.vertices()[static_cast<std::size_t>(w)].edges)
      if (topology_.isSilhouette(e, x)) silhouette.push_back(e);
    if (silhouette.size() != 2) return false;
    for (int i = 0; i < 2; ++i) {
      const std::optional<SidedLine> line = occluderEdgeLine(silhouette[i], x);
      if (!line) return false;
      pic.carriers[i] = carrierOf(silhouette[i]);
      pic.lines[i] = *line;
      // Which way the edge leaves w's image: a point a little along it.
      const TopologyEdge& e = topology_.edges()[static_cast<std::size_t>(silhouette[i])];
      const Vec3 other = position(e.v0 == w ? e.v1 : e.v0);
      const std::optional<P2> q = projected(chart_, x, pw + (other - pw) * 1e-3);
      if (!q) return false;
      const std::optional<P2> d = along(*line, *q - pic.p);
      if (!d) return false;
      pic.rays[i] = *d;
    }
    return true;
  }

  bool crossingPoint(LocalPicture& pic, int e1, int e2, const Vec3& x) const {
    pic.point = LocalPicture::Point::Crossing;
    pic.label.kind = Kind::OccluderEdgeCrossing;
    for (int i = 0; i < 2; ++i) {
      const std::optional<SidedLine> line = occluderEdgeLine(i == 0 ? e1 : e2, x);
      if (!line) return false;
      pic.carriers[i] = carrierOf(i == 0 ? e1 : e2);
      pic.lines[i] = *line;
      pic.rays[i] = perp(line->g);
    }
    const std::optional<P2> p = meetLines(pic.lines[0], pic.lines[1]);
    if (!p) return false;
    pic.p = *p;
    pic.label.features = crossingFeatures(pic.carriers[0], pic.carriers[1]);
    return true;
  }

  bool occluderL(LocalPicture& pic, int edge, const Vec3& x) const {
    return setL(pic, occluderEdgeLine(edge, x), carrierOf(edge), false);
  }

  bool lightEdgeL(LocalPicture& pic, int k, const Vec3& x) const {
    return setL(pic, lightEdgeLine(k, x), lightCarrier(k), true);
  }

  static bool setL(LocalPicture& pic, const std::optional<SidedLine>& line, Carrier carrier, bool lightEdge) {
    if (!line) return false;
    pic.carriers[2] = std::move(carrier);
    pic.lines[2] = *line;
    pic.lIsLightEdge = lightEdge;
    return true;
  }
};

double angleCcw(P2 from, P2 to) {
  double a = std::atan2(cross2(from, to), dot2(from, to));
  return a < 0 ? a + 2 * M_PI : a;
}

/// The boundary of the visible region near the event, on one side of it:
/// directed pieces of the picture's lines, visible on their left, chained
/// from where they enter the picture to where they leave it (or closed).
/// Nodes below `exitBase` are vertices (a label each); above, the exits:
/// exitBase + 2·line + (1 at the line's far end along its direction).
struct LocalBoundary {
  struct Path {
    int entry = -1, exit = -1;  ///< exit nodes; -1 for a closed loop
    std::vector<int> nodes;     ///< vertex nodes in order
  };
  std::vector<Path> paths;
  std::vector<Label> labels;                  ///< of the vertex nodes
  std::vector<std::array<int, 2>> nodeLines;  ///< the two lines through each vertex node
  std::vector<std::optional<P2>> nodeAt;      ///< each vertex node in the chart at the face's point
  int exitBase = 0;

  bool isExit(int node) const { return node >= exitBase; }
  int exitOf(int line, bool far) const { return exitBase + 2 * line + (far ? 1 : 0); }
  int lineOfExit(int node) const { return (node - exitBase) / 2; }
};

/// The lines of a picture as the splice needs them: what each is, and the
/// way to its far exit in the chart at the face's point.
struct PictureLines {
  std::vector<Carrier> carriers;
  std::vector<P2> forward;
};

/// A piece of a picture's line between two nodes, directed so that the
/// visible side is on its left.
struct BoundaryPiece {
  int from, to, line;
};

/// Chains pieces into `out`'s paths: every vertex node has one piece in and
/// one out, or none. A node the boundary passes straight through on one
/// line (the other line there bounds nothing) is no vertex: its pieces are
/// joined first.
bool chainPieces(std::vector<BoundaryPiece> pieces, LocalBoundary& out) {
  for (int v = 0; v < out.exitBase; ++v) {
    std::vector<std::size_t> in, outgoing;
    for (std::size_t k = 0; k < pieces.size(); ++k) {
      if (pieces[k].to == v) in.push_back(k);
      if (pieces[k].from == v) outgoing.push_back(k);
    }
    if (in.size() == 1 && outgoing.size() == 1 && in[0] != outgoing[0] &&
        pieces[in[0]].line == pieces[outgoing[0]].line) {
      pieces[in[0]].to = pieces[outgoing[0]].to;
      pieces.erase(pieces.begin() + static_cast<long>(outgoing[0]));
    }
  }
  std::vector<int> entering(static_cast<std::size_t>(out.exitBase), 0), leavingCount(entering);
  std::map<int, std::size_t> leaving;  // node → piece
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    if (!out.isExit(pieces[k].from)) ++leavingCount[static_cast<std::size_t>(pieces[k].from)];
    if (!out.isExit(pieces[k].to)) ++entering[static_cast<std::size_t>(pieces[k].to)];
    if (leaving.count(pieces[k].from)) return false;
    leaving[pieces[k].from] = k;
  }
  for (std::size_t v = 0; v < entering.size(); ++v)
    if (entering[v] != leavingCount[v] || entering[v] > 1) return false;
  std::vector<bool> used(pieces.size(), false);
  auto follow = [&](std::size_t k, LocalBoundary::Path& path) {
    while (true) {
      used[k] = true;
      const int to = pieces[k].to;
      if (out.isExit(to)) {
        path.exit = to;
        return true;
      }
      if (path.entry < 0 && to == path.nodes.front()) return true;  // closed
      path.nodes.push_back(to);
      const auto it = leaving.find(to);
      if (it == leaving.end() || used[it->second]) return false;
      k = it->second;
    }
  };
  for (std::size_t k = 0; k < pieces.size(); ++k)
    if (out.isExit(pieces[k].from)) {
      LocalBoundary::Path path;
      path.entry = pieces[k].from;
      if (!follow(k, path)) return false;
      out.paths.push_back(std::move(path));
    }
  for (std::size_t k = 0; k < pieces.size(); ++k)
    if (!used[k]) {
      LocalBoundary::Path path;
      path.nodes.push_back(pieces[k].from);
      if (!follow(k, path)) return false;
      out.paths.push_back(std::move(path));
    }
  return true;
}

Label meetingLabel(const Carrier& a, const Carrier& b) {
  Label label;
  if (a.lightEdge >= 0 || b.lightEdge >= 0) {
    label.kind = Kind::LightEdgeOccluderEdge;
    label.a = a.lightEdge >= 0 ? a.lightEdge : b.lightEdge;
    label.features = a.lightEdge >= 0 ? b.edge : a.edge;
  } else {
    label.kind = Kind::OccluderEdgeCrossing;
    label.features = crossingFeatures(a, b);
  }
  return label;
}

/// What is visible near the event in the local picture, P on `side` of L
/// (coordinates centred on P, L at distance 1).
class LocalVisibility {
 public:
  using Point = LocalPicture::Point;

  static std::optional<LocalVisibility> of(const LocalPicture& pic, int side) {
    LocalVisibility v(pic, side);
    // The occluder vertex's image: the sector from `first` counter-clockwise
    // to `second` is blocked, the one starting on c1's blocked side ...
    if (pic.point == Point::OccluderVertex) {
      const bool fromC1 = dot2(pic.lines[0].g, perp(pic.rays[0])) * pic.lines[0].bad > 0;
      if (!fromC1) std::swap(v.first_, v.second_);
      // ... and c2's blocked side must face into it (else the edges
      // disagree): its clockwise side where the sector ends there,
      // counter-clockwise where it starts there.
      const P2 inside = fromC1 ? perp(pic.rays[1]) * -1.0 : perp(pic.rays[1]);
      if (!(dot2(pic.lines[1].g, inside) * pic.lines[1].bad > 0)) return std::nullopt;
      v.sectorWidth_ = angleCcw(v.first_, v.second_);
    }
    return v;
  }

  /// Line i's value at y (0: through P; L: at distance 1 on P's `side`).
  double value(int i, P2 y) const { return dot2(pic_.lines[i].g, y) + (i == 2 ? offset_ : 0.0); }

  bool visible(P2 y) const {
    bool lit = true, blocked = false;
    switch (pic_.point) {
      case Point::LightVertex: lit = !bad(0, y) && !bad(1, y); break;
      case Point::OccluderVertex: blocked = angleCcw(first_, y) < sectorWidth_; break;
      case Point::Crossing: blocked = bad(0, y) || bad(1, y); break;
    }
    if (pic_.lIsLightEdge) lit = lit && !bad(2, y);
    else blocked = blocked || bad(2, y);
    return lit && !blocked;
  }

  double offset() const { return offset_; }

 private:
  LocalVisibility(const LocalPicture& pic, int side)
      : pic_(pic), offset_(side), first_(pic.rays[0]), second_(pic.rays[1]) {}
  bool bad(int i, P2 y) const { return value(i, y) * pic_.lines[i].bad > 0; }

  const LocalPicture& pic_;
  double offset_;
  P2 first_, second_;
  double sectorWidth_ = 0;
};

std::optional<LocalBoundary> localBoundary(const LocalPicture& pic, int side) {
  using Point = LocalPicture::Point;
  const std::array<SidedLine, 3>& lines = pic.lines;
  const std::optional<LocalVisibility> seen = LocalVisibility::of(pic, side);
  if (!seen) return std::nullopt;
  const double offset = seen->offset();
  auto value = [&](int i, P2 y) { return seen->value(i, y); };
  auto visible = [&](P2 y) { return seen->visible(y); };

  LocalBoundary out;
  out.exitBase = 3;
  out.labels.resize(3);
  out.labels[0] = pic.label;
  out.nodeLines = {{{0, 1}}, {{0, 2}}, {{1, 2}}};
  out.nodeAt = {pic.p, meetLines(pic.lines[0], pic.lines[2]), meetLines(pic.lines[1], pic.lines[2])};
  // The meetings of L with c1 and c2, as points and as parameters along each.
  const P2 foot = lines[2].g * -offset, dirL = perp(lines[2].g);
  std::array<std::optional<P2>, 2> meeting;
  for (int i = 0; i < 2; ++i) {
    const double along = dot2(lines[2].g, pic.rays[i]);
    if (!(std::fabs(along) > kSmallestSine)) return std::nullopt;  // parallel to L
    const double t = -offset / along;
    const bool ray = pic.point != Point::Crossing;
    if (!ray || t > 0) meeting[i] = pic.rays[i] * t;
    out.labels[1 + i] = meetingLabel(pic.carriers[2], pic.carriers[i]);
  }
  double reach = 1;
  for (const auto& m : meeting)
    if (m) reach = std::max(reach, length2(*m));
  reach *= 4;

  std::vector<BoundaryPiece> pieces;
  auto addPieces = [&](int line, P2 origin, P2 dir, bool wholeLine, std::vector<std::pair<double, int>> nodes) {
    std::sort(nodes.begin(), nodes.end());
    // Pieces between consecutive stops; the ends are exits (or P for a ray).
    std::vector<std::pair<double, int>> stops;
    if (wholeLine) stops.push_back({-std::numeric_limits<double>::infinity(), out.exitOf(line, false)});
    stops.insert(stops.end(), nodes.begin(), nodes.end());
    stops.push_back({std::numeric_limits<double>::infinity(), out.exitOf(line, true)});
    for (std::size_t k = 0; k + 1 < stops.size(); ++k) {
      const double t0 = stops[k].first, t1 = stops[k + 1].first;
      double mid;
      if (std::isfinite(t0) && std::isfinite(t1)) mid = 0.5 * (t0 + t1);
      else if (std::isfinite(t0)) mid = t0 + reach;
      else if (std::isfinite(t1)) mid = t1 - reach;
      else mid = 0;
      const P2 m = origin + dir * mid;
      double clearance = std::numeric_limits<double>::infinity();
      for (int other = 0; other < 3; ++other)
        if (other != line) clearance = std::min(clearance, std::fabs(value(other, m)));
      if (!(clearance > 1e-9 * reach)) return false;
      const P2 step = perp(dir) * (0.25 * clearance);
      const bool left = visible(m + step), right = visible(m - step);
      if (left == right) continue;
      if (left) pieces.push_back({stops[k].second, stops[k + 1].second, line});
      else pieces.push_back({stops[k + 1].second, stops[k].second, line});
    }
    return true;
  };
  const bool rays = pic.point != Point::Crossing;
  for (int i = 0; i < 2; ++i) {
    std::vector<std::pair<double, int>> nodes{{0.0, 0}};
    if (meeting[i]) nodes.push_back({dot2(*meeting[i], pic.rays[i]), 1 + i});
    if (!addPieces(i, {0, 0}, pic.rays[i], !rays, nodes)) return std::nullopt;
  }
  {
    std::vector<std::pair<double, int>> nodes;
    for (int i = 0; i < 2; ++i)
      if (meeting[i]) nodes.push_back({dot2(*meeting[i] - foot, dirL), 1 + i});
    if (nodes.size() == 2 && nodes[0].first == nodes[1].first) return std::nullopt;
    if (!addPieces(2, foot, dirL, true, nodes)) return std::nullopt;
  }

  if (!chainPieces(std::move(pieces), out)) return std::nullopt;
  return out;
}

/// The boundary near a strip event with e's image on `side` of E's line
/// (the after-picture's geometry, e's outline moved across for the other
/// side). Nodes: 0 = E ∩ start line, 1 = e ∩ start line, 2 = E ∩ end line,
/// 3 = e ∩ end line; the picture is the rectangle of the strip.
std::optional<LocalBoundary> stripBoundary(const StripPicture& pic, int side) {
  // e's outline moved so that its image lies at the picture's offset on
  // `side` of E's line (nothing moves for the point's own side when the
  // point's offset is the picture's).
  std::array<SidedLine, 4> lines = pic.lines;
  const P2 shift = pic.across * (side * pic.pictureOffset - pic.offset);
  for (std::size_t i = 1; i < 4; ++i)
    if (i == 1 || pic.ends[i - 2] == StripEnd::OccluderVertex) lines[i].h -= dot2(lines[i].g, shift);
  auto value = [&](std::size_t i, P2 y) { return dot2(lines[i].g, y) + lines[i].h; };
  auto bad = [&](std::size_t i, P2 y) { return value(i, y) * lines[i].bad > 0; };
  auto visible = [&](P2 y) {
    // e's outline is the corner of its lines at an occluder vertex end; an
    // outline crossing at an end covers its own side whatever e does.
    bool lit = !bad(0, y), occluded = bad(1, y), covered = false;
    for (std::size_t end = 0; end < 2; ++end) {
      switch (pic.ends[end]) {
        case StripEnd::LightVertex: lit = lit && !bad(2 + end, y); break;
        case StripEnd::OccluderVertex: occluded = occluded && bad(2 + end, y); break;
        case StripEnd::Crossing: covered = covered || bad(2 + end, y); break;
      }
    }
    return lit && !occluded && !covered;
  };
  const double band = 2 * pic.pictureOffset, length = pic.end - pic.start;
  const double t0 = pic.start - pic.reach, t1 = pic.end + pic.reach;
  const double s0 = pic.lightS - band, s1 = pic.lightS + band;
  auto inside = [&](P2 y, double slack) {
    const double t = dot2(pic.along, y), s = dot2(pic.across, y);
    return t > t0 + slack && t < t1 - slack && s > s0 + slack * band / length && s < s1 - slack * band / length;
  };

  LocalBoundary out;
  out.exitBase = 4;
  out.labels.resize(4);
  out.nodeAt.resize(4);
  const std::array<std::array<int, 2>, 4> nodeLines{{{0, 2}, {1, 2}, {0, 3}, {1, 3}}};
  std::array<P2, 4> pictureNodes;
  out.nodeLines.assign(nodeLines.begin(), nodeLines.end());
  for (std::size_t node = 0; node < 4; ++node) {
    const std::size_t end = node / 2;
    const bool onLight = node % 2 == 0;
    const auto [a, b] = nodeLines[node];
    if ((onLight && pic.ends[end] == StripEnd::LightVertex) || (!onLight && pic.ends[end] == StripEnd::OccluderVertex))
      out.labels[node] = pic.endLabels[end];
    else out.labels[node] = meetingLabel(pic.carriers[static_cast<std::size_t>(a)], pic.carriers[static_cast<std::size_t>(b)]);
    const std::optional<P2> q = meetLines(lines[static_cast<std::size_t>(a)], lines[static_cast<std::size_t>(b)]);
    if (!q || !inside(*q, 1e-9 * length)) return std::nullopt;
    pictureNodes[node] = *q;
    out.nodeAt[node] = meetLines(pic.lines[static_cast<std::size_t>(a)], pic.lines[static_cast<std::size_t>(b)]);
  }
  if (const std::optional<P2> q = meetLines(lines[2], lines[3]); q && inside(*q, -1e-9 * length)) return std::nullopt;

  std::vector<BoundaryPiece> pieces;
  for (std::size_t line = 0; line < 4; ++line) {
    const SidedLine& l = lines[line];
    const P2 foot = l.g * -l.h, dir = pic.forward[line];
    // The line's stretch in the rectangle: u along dir from foot.
    double u0 = -std::numeric_limits<double>::infinity(), u1 = std::numeric_limits<double>::infinity();
    auto clip = [&](P2 axis, double lo, double hi) {
      const double base = dot2(axis, foot), rate = dot2(axis, dir);
      if (std::fabs(rate) < kSmallestSine) return base > lo && base < hi;
      double a = (lo - base) / rate, b = (hi - base) / rate;
      if (a > b) std::swap(a, b);
      u0 = std::max(u0, a);
      u1 = std::min(u1, b);
      return u0 < u1;
    };
    if (!clip(pic.along, t0, t1) || !clip(pic.across, s0, s1)) return std::nullopt;
    std::vector<std::pair<double, int>> stops{{u0, out.exitOf(static_cast<int>(line), false)}};
    for (std::size_t node = 0; node < 4; ++node)
      if (nodeLines[node][0] == static_cast<int>(line) || nodeLines[node][1] == static_cast<int>(line))
        stops.push_back({dot2(pictureNodes[node] - foot, dir), static_cast<int>(node)});
    stops.push_back({u1, out.exitOf(static_cast<int>(line), true)});
    std::sort(stops.begin(), stops.end());
    if (stops.front().second != out.exitOf(static_cast<int>(line), false) ||
        stops.back().second != out.exitOf(static_cast<int>(line), true))
      return std::nullopt;
    for (std::size_t k = 0; k + 1 < stops.size(); ++k) {
      const P2 m = foot + dir * (0.5 * (stops[k].first + stops[k + 1].first));
      double clearance = std::numeric_limits<double>::infinity();
      for (std::size_t other = 0; other < 4; ++other)
        if (other != line) clearance = std::min(clearance, std::fabs(value(other, m)));
      if (!(clearance > 1e-9 * length)) return std::nullopt;
      const P2 step = perp(dir) * (0.25 * std::min(clearance, 0.5 * band));
      const bool left = visible(m + step), right = visible(m - step);
      if (left == right) continue;
      if (left) pieces.push_back({stops[k].second, stops[k + 1].second, static_cast<int>(line)});
      else pieces.push_back({stops[k + 1].second, stops[k].second, static_cast<int>(line)});
    }
  }
  if (!chainPieces(std::move(pieces), out)) return std::nullopt;
  return out;
}

/// The lines a label's vertex lies on; an occluder vertex's image lies on
/// every edge ending there (`wildcard`).
struct LabelLines {
  std::vector<Carrier> lines;
  const Vec3* wildcard = nullptr;
};

LabelLines linesOf(const Label& label, int lightSize) {
  LabelLines out;
  const auto& f = label.features;
  switch (label.kind) {
    case Kind::LightVertex:
      out.lines = {lightCarrier((label.a + lightSize - 1) % lightSize), lightCarrier(label.a)};
      break;
    case Kind::HorizonVertex:
      out.lines = {lightCarrier(label.a), Carrier{Carrier::kHorizon, {}}};
      break;
    case Kind::LightEdgeOccluderEdge:
      if (f.size() == 2) out.lines = {lightCarrier(label.a), occluderCarrier(f[0], f[1])};
      break;
    case Kind::HorizonOccluderEdge:
      if (f.size() == 2) out.lines = {Carrier{Carrier::kHorizon, {}}, occluderCarrier(f[0], f[1])};
      break;
    case Kind::OccluderVertex:
      if (f.size() == 1) out.wildcard = &f[0];
      break;
    case Kind::OccluderEdgeCrossing:
      if (f.size() == 4) out.lines = {occluderCarrier(f[0], f[1]), occluderCarrier(f[2], f[3])};
      break;
  }
  return out;
}

/// The one line a loop edge from label a to label b runs along.
std::optional<Carrier> lineBetween(const Label& a, const Label& b, int lightSize) {
  const LabelLines la = linesOf(a, lightSize), lb = linesOf(b, lightSize);
  auto onWildcard = [](const Carrier& c, const Vec3* w) {
    return c.lightEdge == Carrier::kOccluder && (c.edge[0] == *w || c.edge[1] == *w);
  };
  std::vector<Carrier> common;
  if (la.wildcard && lb.wildcard) return std::nullopt;
  if (la.wildcard || lb.wildcard) {
    const LabelLines& known = la.wildcard ? lb : la;
    const Vec3* w = la.wildcard ? la.wildcard : lb.wildcard;
    for (const Carrier& c : known.lines)
      if (onWildcard(c, w)) common.push_back(c);
  } else {
    for (const Carrier& c : la.lines)
      if (std::find(lb.lines.begin(), lb.lines.end(), c) != lb.lines.end()) common.push_back(c);
  }
  if (common.size() != 1) return std::nullopt;
  return common.front();
}

/// Twice the signed area of a loop in the chart.
double signedArea(const std::vector<Vec3>& loop, const Chart& chart) {
  double sum = 0;
  for (std::size_t i = 0; i < loop.size(); ++i)
    sum += cross2(chart.of(loop[i]), chart.of(loop[(i + 1) % loop.size()]));
  return sum;
}

/// The region the event changes seen from x (the triangle of a point's
/// picture's three lines, the quadrilateral of a strip), and whether the
/// scene can change what the after-picture says of it. The event moves L
/// across P (or one line across another), so that region is what changes
/// between the faces. Where the mesh
/// lacks an event (two events on one curve, one not recorded, as in
/// degenerate contacts and alignments) another feature lies in it at x's
/// scale: an object the neighbour's labels do not name in a part that
/// becomes visible, or the hiding object's own outline in a part that
/// becomes hidden. Conservative, in doubles with a margin: true only where
/// every polygon is clearly out of the way. (The region can reach past
/// where other named objects bound it: those are not tested.)
class ChangedRegion {
 public:
  ChangedRegion(const AspectEditContext& context, const Chart& chart, const Vec3& x, const ScenePolygon& receiver)
      : context_(context), chart_(chart), x_(x), receiver_(receiver) {}

  void addGenerators(const SurfaceGenerators& g) {
    const SceneTopology& topology = context_.topology;
    for (int v : g.vertices) {
      const TopologyVertex& vertex = topology.vertices()[static_cast<std::size_t>(v)];
      generatorObjects_.insert(vertex.object);
      generatorEdges_.insert(vertex.edges.begin(), vertex.edges.end());
    }
    for (int e : g.edges) {
      generatorObjects_.insert(topology.edges()[static_cast<std::size_t>(e)].object);
      generatorEdges_.insert(e);
    }
  }

  void addNamedObjects(const VisibleRegion& aspect) {
    for (const RegionLoop& loop : aspect.loops)
      for (const Label& label : loop.labels)
        for (const Vec3& feature : label.features)
          if (const auto it = context_.objectsAt.find(feature); it != context_.objectsAt.end())
            namedObjects_.insert(it->second.begin(), it->second.end());
  }

  /// `corners` (a convex polygon on the light plane, in the chart);
  /// `visibleAfter`: what the after-picture says of its inside;
  /// `outlineToo`: where it becomes visible, the hiding objects' outline
  /// must stay out of it as well (their other edges are in no picture).
  bool holds(const std::vector<P2>& corners, bool visibleAfter, bool outlineToo = false) const {
    const double margin = context_.margin;
    const std::size_t n = corners.size();
    std::vector<Vec3> t(n);
    Box3 box;
    box.add(x_);
    P2 centroid;
    for (std::size_t i = 0; i < n; ++i) {
      t[i] = chart_.lift(corners[i]);
      box.add(t[i]);
      centroid = centroid + corners[i] * (1.0 / static_cast<double>(n));
    }
    const Vec3 middle = chart_.lift(centroid);
    box.lo -= Vec3{margin, margin, margin};
    box.hi += Vec3{margin, margin, margin};
    std::vector<Vec3> sideNormals(n);
    for (std::size_t i = 0; i < n; ++i) {
      Vec3 normal = cross(t[i] - x_, t[(i + 1) % n] - x_);
      const double size = norm(normal);
      if (!(size > 0)) return false;
      normal = normal / size;
      if (dot(normal, middle - x_) < 0) normal = normal * -1.0;
      sideNormals[i] = normal;
    }
    // Values positive inside: the sides, the light's plane (beyond it
    // nothing hides the light), x's level (behind it nothing hides either).
    auto outside = [&](const Vec3* points, std::size_t count, bool touching) {
      const double limit = touching ? margin : -margin;
      auto allBelow = [&](auto value, double bound) {
        for (std::size_t k = 0; k < count; ++k)
          if (!(value(points[k]) < bound)) return false;
        return true;
      };
      auto allAtMost = [&](auto value, double bound) {
        for (std::size_t k = 0; k < count; ++k)
          if (!(value(points[k]) <= bound)) return false;
        return true;
      };
      for (const Vec3& n : sideNormals)
        if (allBelow([&](const Vec3& q) { return dot(n, q - x_); }, limit)) return true;
      // (On the light's plane itself, as a ceiling around the light, nothing
      // hides it either: exactly, in doubles.)
      auto lightSide = [&](const Vec3& q) { return dot(chart_.n, q - chart_.origin); };
      if (allBelow(lightSide, limit) || allAtMost(lightSide, 0.0)) return true;
      if (allBelow([&](const Vec3& q) { return -dot(chart_.n, q - x_); }, margin)) return true;
      // A plane through x and an edge of the polygon (or the segment) with
      // every vertex on one side and the region's corners beyond it on the
      // other (the edge's image line separating them). A generator's may
      // hold corners, to within rounding only: a corner nearer than the
      // margin but not on it may be cut off by a sliver the edit would miss.
      const double onPlane = 1e-4 * margin;
      for (std::size_t k = 0; k < (count == 2 ? 1 : count); ++k) {
        Vec3 edgeNormal = cross(points[k] - x_, points[(k + 1) % count] - x_);
        const double size = norm(edgeNormal);
        if (!(size > 0)) continue;
        edgeNormal = edgeNormal / size;
        for (const double sign : {1.0, -1.0}) {
          auto value = [&](const Vec3& q) { return sign * dot(edgeNormal, q - x_); };
          bool separated = true;
          for (std::size_t i = 0; i < count && separated; ++i) separated = value(points[i]) > -0.5 * margin;
          for (const Vec3& corner : t) {
            const double v = value(corner);
            separated = separated && (v < -margin || (touching && std::fabs(v) <= onPlane));
          }
          if (separated) return true;
        }
      }
      return false;
    };
    const SceneTopology& topology = context_.topology;
    if (visibleAfter) {
      // Nothing may hide any of it (what lies on or behind the receiver's
      // plane cannot: the reference's rule). The objects the neighbour's
      // labels name are no exception: one named for another loop can still
      // cut the new stretch (session 26: on clutter-1000's floor a loop born
      // across an EEE event was cut by a box edge named in the other loop,
      // and the uncut triangle put values up to 11 % off). Their polygons,
      // like the generators', may touch it to within rounding.
      for (const ScenePolygon& polygon : context_.frame.polygons) {
        if (!polygon.bounds.overlaps(box) || hidesNothingOf(polygon, receiver_, context_.sceneSize)) continue;
        const bool touching =
            generatorObjects_.count(polygon.objectIndex) > 0 || namedObjects_.count(polygon.objectIndex) > 0;
        if (!outside(polygon.vertices.data(), polygon.vertices.size(), touching)) return false;
      }
      if (!outlineToo) return true;
    }
    // Hidden whole: no outline edge of the hiding objects may cross it.
    for (int object : generatorObjects_)
      for (int polygonId : topology.objectPolygons(object)) {
        if (!context_.frame.polygons[static_cast<std::size_t>(polygonId)].bounds.overlaps(box)) continue;
        for (int i = 0; i < topology.polygonSize(polygonId); ++i) {
          const int e = topology.polygonEdge(polygonId, i);
          if (!topology.isSilhouette(e, x_)) continue;
          const TopologyEdge& edge = topology.edges()[static_cast<std::size_t>(e)];
          const std::array<Vec3, 2> ends{topology.vertices()[static_cast<std::size_t>(edge.v0)].position,
                                         topology.vertices()[static_cast<std::size_t>(edge.v1)].position};
          if (!outside(ends.data(), 2, generatorEdges_.count(e) > 0)) return false;
        }
      }
    return true;
  }

 private:
  const AspectEditContext& context_;
  const Chart& chart_;
  Vec3 x_;
  const ScenePolygon& receiver_;
  std::set<int> generatorObjects_, generatorEdges_, namedObjects_;
};

/// How many features a label of each kind names (more: a degenerate vertex
/// on several features at once, whose naming depends on the point).
std::size_t featuresOf(Kind kind) {
  switch (kind) {
    case Kind::LightVertex:
    case Kind::HorizonVertex: return 0;
    case Kind::OccluderVertex: return 1;
    case Kind::LightEdgeOccluderEdge:
    case Kind::HorizonOccluderEdge: return 2;
    case Kind::OccluderEdgeCrossing: return 4;
  }
  return 0;
}

/// Whether chart points on the image line of occluder edge (a, b) seen
/// from x lie on the edge's image: between its ends' images, or past the
/// one end's image on the edge's side where the other end is not towards
/// the light from x (to within 1e-9 of the image's size; the picture's
/// own vertices at an end lie there exactly).
bool onImage(const Chart& chart, const Vec3& a, const Vec3& b, const Vec3& x, const std::vector<P2>& points) {
  const std::optional<P2> pa = projected(chart, x, a), pb = projected(chart, x, b);
  if (!pa && !pb) return false;
  const P2 from = pa ? *pa : *pb;
  const Vec3& start = pa ? a : b;
  const Vec3& other = pa ? b : a;
  double reach = 0;
  P2 dir;
  if (pa && pb) {
    dir = *pb - *pa;
    reach = 1;
  } else {
    const std::optional<P2> near = projected(chart, x, start + (other - start) * 1e-3);
    if (!near) return false;
    dir = *near - from;
  }
  const double size = dot2(dir, dir);
  if (!(size > 0)) return false;
  double scale = length2(from) + std::sqrt(size);
  for (const P2& q : points) scale = std::max(scale, length2(q));
  const double slack = 1e-9 * scale / std::sqrt(size);
  for (const P2& q : points) {
    const double t = dot2(q - from, dir) / size;
    if (!(t > -slack) || (reach > 0 && !(t < reach + slack))) return false;
  }
  return true;
}

/// The neighbour's aspect `from` with the local boundary before the event
/// (`was`, found in its loops by labels) replaced by the one after (`now`);
/// the result's geometry from the face's point x.
AspectEditResult splice(const VisibleRegion& from, const LocalBoundary& was, const LocalBoundary& now,
                        const PictureLines& lines, const Chart& chart, const Light& light, const Vec3& x,
                        const Vec3& normal) {
  auto refuse = [](Refusal r) { return AspectEditResult{std::nullopt, r}; };
  const int lightSize = static_cast<int>(light.polygon.size());
  // The after-boundary's vertices on an occluder edge's line must lie on the
  // edge's image from x: past its end the line hides nothing (an edge
  // through the receiver's plane, an edge shorter than the picture).
  for (const LocalBoundary::Path& path : now.paths)
    for (int node : path.nodes)
      for (int line : now.nodeLines[static_cast<std::size_t>(node)]) {
        const Carrier& carrier = lines.carriers[static_cast<std::size_t>(line)];
        const std::optional<P2>& at = now.nodeAt[static_cast<std::size_t>(node)];
        if (carrier.lightEdge != Carrier::kOccluder) continue;
        if (!at || !onImage(chart, carrier.edge[0], carrier.edge[1], x, {*at})) return refuse(Refusal::Degenerate);
      }
  // The neighbour's loops; `taken` marks labels that belong to the local
  // boundary before the event.
  const std::vector<RegionLoop>& loops = from.loops;
  for (const RegionLoop& loop : loops)
    if (loop.labels.size() != loop.vertices.size() || loop.labels.size() < 3) return refuse(Refusal::NoMatch);
  std::map<Label, std::pair<std::size_t, std::size_t>> where;  // label → (loop, position)
  for (std::size_t l = 0; l < loops.size(); ++l)
    for (std::size_t i = 0; i < loops[l].labels.size(); ++i)
      if (!where.emplace(loops[l].labels[i], std::make_pair(l, i)).second) return refuse(Refusal::NoMatch);
  auto labelAt = [&](std::size_t l, long i) -> const Label& {
    const long n = static_cast<long>(loops[l].labels.size());
    return loops[l].labels[static_cast<std::size_t>(((i % n) + n) % n)];
  };
  auto lineCarrier = [&](int exitNode) -> const Carrier& {
    return lines.carriers[static_cast<std::size_t>(was.lineOfExit(exitNode))];
  };

  struct Cut {
    long start = 0;  ///< first position removed (or the position after the gap)
    long count = 0;
    int entry = -1, exit = -1;
  };
  std::map<std::size_t, std::vector<Cut>> cuts;
  std::set<std::size_t> removedLoops;
  std::set<std::pair<std::size_t, long>> takenPositions;
  // Where the after-picture's vertices on L lie at x: what finds the
  // stretch of L a vertex-free piece of the before-picture was (the
  // neighbour's loops rebuilt at x hold their stretches there; seen from
  // the neighbour's point, P can be far from L).
  const std::vector<std::vector<Vec3>> fromAtX = rebuildAspect(from, light, x, normal);
  for (const LocalBoundary::Path& path : was.paths) {
    if (path.nodes.empty()) {
      // A piece of a line passing the event with no vertex: the loop edge
      // along that line the same way whose stretch at x holds the new
      // vertices on it.
      const int line = was.lineOfExit(path.entry);
      std::vector<P2> newOnL;
      for (const LocalBoundary::Path& added : now.paths)
        for (int node : added.nodes) {
          const std::array<int, 2>& on = now.nodeLines[static_cast<std::size_t>(node)];
          if (on[0] != line && on[1] != line) continue;
          const std::optional<P2>& q = now.nodeAt[static_cast<std::size_t>(node)];
          if (!q) return refuse(Refusal::Degenerate);
          newOnL.push_back(*q);
        }
      if (newOnL.empty()) return refuse(Refusal::NoMatch);
      const Carrier& carrier = lines.carriers[static_cast<std::size_t>(line)];
      const P2 dirL =
          lines.forward[static_cast<std::size_t>(line)] * (path.entry == was.exitOf(line, false) ? 1.0 : -1.0);
      std::optional<std::pair<std::size_t, long>> found;
      int candidates = 0;
      for (std::size_t l = 0; l < loops.size(); ++l)
        for (long i = 0; i < static_cast<long>(loops[l].labels.size()); ++i) {
          const std::optional<Carrier> c = lineBetween(labelAt(l, i), labelAt(l, i + 1), lightSize);
          if (!c || !(*c == carrier)) continue;
          const std::size_t n = loops[l].vertices.size();
          const P2 a = chart.of(fromAtX[l][static_cast<std::size_t>(i)]);
          const P2 b = chart.of(fromAtX[l][static_cast<std::size_t>(i + 1) % n]);
          const P2 e = b - a;
          if (!(dot2(e, dirL) > 0)) continue;
          bool holds = true;
          for (const P2& q : newOnL) {
            const double t = dot2(q - a, e) / dot2(e, e);
            holds = holds && t > 0 && t < 1;
          }
          if (holds) {
            found = std::make_pair(l, (i + 1) % static_cast<long>(n));
            ++candidates;
          }
        }
      if (candidates != 1) return refuse(Refusal::NoMatch);
      cuts[found->first].push_back({found->second, 0, path.entry, path.exit});
      continue;
    }
    const auto it = where.find(was.labels[static_cast<std::size_t>(path.nodes.front())]);
    if (it == where.end()) return refuse(Refusal::NoMatch);
    const auto [l, first] = it->second;
    const long count = static_cast<long>(path.nodes.size()), size = static_cast<long>(loops[l].labels.size());
    if (count > size || (path.entry < 0 && count != size)) return refuse(Refusal::NoMatch);
    for (long k = 0; k < count; ++k) {
      if (!(labelAt(l, static_cast<long>(first) + k) == was.labels[static_cast<std::size_t>(path.nodes[k])]))
        return refuse(Refusal::NoMatch);
      if (!takenPositions.insert({l, (static_cast<long>(first) + k) % size}).second) return refuse(Refusal::NoMatch);
    }
    if (path.entry < 0) {  // a whole loop that vanishes
      removedLoops.insert(l);
      continue;
    }
    const long start = static_cast<long>(first);
    const std::optional<Carrier> in = lineBetween(labelAt(l, start - 1), labelAt(l, start), lightSize);
    const std::optional<Carrier> out = lineBetween(labelAt(l, start + count - 1), labelAt(l, start + count), lightSize);
    if (!in || !out || !(*in == lineCarrier(path.entry)) || !(*out == lineCarrier(path.exit)))
      return refuse(Refusal::NoMatch);
    cuts[l].push_back({start, count, path.entry, path.exit});
  }
  // The after-picture's vertices must be new (or come back where they were cut).
  for (const LocalBoundary::Path& path : now.paths)
    for (int node : path.nodes) {
      const auto it = where.find(now.labels[static_cast<std::size_t>(node)]);
      if (it != where.end() && !takenPositions.count({it->second.first, static_cast<long>(it->second.second)}))
        return refuse(Refusal::NoMatch);
    }

  // Loops with cuts fall apart into chains, each from the exit of one cut
  // to the entry of the next; the after-picture's paths join them again.
  struct Chain {
    std::vector<Label> labels;
    int startExit = -1, endEntry = -1;
  };
  std::vector<Chain> chains;
  for (auto& [l, loopCuts] : cuts) {
    const long size = static_cast<long>(loops[l].labels.size());
    std::sort(loopCuts.begin(), loopCuts.end(), [](const Cut& a, const Cut& b) { return a.start < b.start; });
    for (std::size_t j = 0; j < loopCuts.size(); ++j) {
      const Cut& cut = loopCuts[j];
      const Cut& next = loopCuts[(j + 1) % loopCuts.size()];
      long length = next.start - (cut.start + cut.count);
      if (loopCuts.size() == 1) length = size - cut.count;
      else length = ((length % size) + size) % size;
      if (length <= 0) return refuse(Refusal::NoMatch);
      Chain chain;
      chain.startExit = cut.exit;
      chain.endEntry = next.entry;
      for (long k = 0; k < length; ++k) chain.labels.push_back(labelAt(l, cut.start + cut.count + k));
      chains.push_back(std::move(chain));
    }
  }
  std::map<int, std::size_t> chainFrom, pathFrom;
  for (std::size_t c = 0; c < chains.size(); ++c)
    if (!chainFrom.emplace(chains[c].startExit, c).second) return refuse(Refusal::NoMatch);
  for (std::size_t p = 0; p < now.paths.size(); ++p)
    if (now.paths[p].entry >= 0 && !pathFrom.emplace(now.paths[p].entry, p).second) return refuse(Refusal::NoMatch);

  VisibleRegion edited;
  edited.lightIndex = from.lightIndex;
  for (std::size_t l = 0; l < loops.size(); ++l)
    if (!cuts.count(l) && !removedLoops.count(l)) {
      RegionLoop loop;
      loop.labels = loops[l].labels;
      edited.loops.push_back(std::move(loop));
    }
  std::vector<bool> chainUsed(chains.size(), false);
  std::size_t pathsUsed = 0;
  for (std::size_t c0 = 0; c0 < chains.size(); ++c0) {
    if (chainUsed[c0]) continue;
    RegionLoop loop;
    std::size_t c = c0;
    while (!chainUsed[c]) {
      chainUsed[c] = true;
      loop.labels.insert(loop.labels.end(), chains[c].labels.begin(), chains[c].labels.end());
      const auto p = pathFrom.find(chains[c].endEntry);
      if (p == pathFrom.end()) return refuse(Refusal::NoMatch);
      ++pathsUsed;
      const LocalBoundary::Path& path = now.paths[p->second];
      for (int node : path.nodes) loop.labels.push_back(now.labels[static_cast<std::size_t>(node)]);
      const auto next = chainFrom.find(path.exit);
      if (next == chainFrom.end()) return refuse(Refusal::NoMatch);
      c = next->second;
    }
    if (c != c0) return refuse(Refusal::NoMatch);
    edited.loops.push_back(std::move(loop));
  }
  if (pathsUsed != pathFrom.size()) return refuse(Refusal::NoMatch);
  for (const LocalBoundary::Path& path : now.paths)
    if (path.entry < 0) {  // a loop that appears
      RegionLoop loop;
      for (int node : path.nodes) loop.labels.push_back(now.labels[static_cast<std::size_t>(node)]);
      edited.loops.push_back(std::move(loop));
    }

  // Geometry at x: outer loops turn counter-clockwise in the chart, holes the other way.
  const std::vector<std::vector<Vec3>> rebuilt = rebuildAspect(edited, light, x, normal);
  for (std::size_t l = 0; l < edited.loops.size(); ++l) {
    if (edited.loops[l].labels.size() < 3) return refuse(Refusal::Invalid);
    edited.loops[l].vertices = rebuilt[l];
    const double area = signedArea(rebuilt[l], chart);
    if (!(std::fabs(area) > 0)) return refuse(Refusal::Invalid);
    edited.loops[l].hole = area < 0;
  }
  std::optional<VisibleRegion> moved = moveAspect(edited, light, x, normal);
  if (!moved) return refuse(Refusal::Invalid);
  return {std::move(moved), Refusal::None};
}

/// The strip event the edge's surfaces make together, if they do: every one
/// an EV surface of one light edge E and one occluder edge e parallel to it
/// (EV of E's ends with e, EV of e's ends with E).
std::optional<StripEvent> stripEventOf(const std::vector<const DiscontinuitySurface*>& events, const Light& light,
                                       const SceneTopology& topology) {
  const int n = static_cast<int>(light.polygon.size());
  auto position = [&](int v) { return topology.vertices()[static_cast<std::size_t>(v)].position; };
  auto parallel = [&](int k, int edge) {
    const TopologyEdge& e = topology.edges()[static_cast<std::size_t>(edge)];
    const ExactVector3 u = toExact(light.polygon[static_cast<std::size_t>((k + 1) % n)]) -
                           toExact(light.polygon[static_cast<std::size_t>(k)]);
    const ExactVector3 v = toExact(position(e.v1)) - toExact(position(e.v0));
    return CGAL::cross_product(u, v) == CGAL::NULL_VECTOR;
  };
  std::optional<std::set<std::pair<int, int>>> common;
  std::map<std::pair<int, int>, std::vector<int>> crossings;  // (E, e) → f of the EEE surfaces
  for (const DiscontinuitySurface* event : events) {
    const SurfaceGenerators& g = event->generators;
    if (event->receiverPlane >= 0 || g.cutPolygon >= 0) return std::nullopt;
    std::set<std::pair<int, int>> pairs;
    if (event->type == EventType::EvLightVertex && g.lightVertex >= 0 && g.lightEdge < 0 && g.vertices.empty() &&
        g.edges.size() == 1) {
      for (int k : {(g.lightVertex + n - 1) % n, g.lightVertex})
        if (parallel(k, g.edges[0])) pairs.insert({k, g.edges[0]});
    } else if (event->type == EventType::EvLightEdge && g.lightEdge >= 0 && g.lightVertex < 0 &&
               g.vertices.size() == 1 && g.edges.empty()) {
      for (int edge : topology.vertices()[static_cast<std::size_t>(g.vertices[0])].edges)
        if (parallel(g.lightEdge, edge)) pairs.insert({g.lightEdge, edge});
    } else if (event->type == EventType::EeeLightEdge && g.lightEdge >= 0 && g.lightVertex < 0 &&
               g.vertices.empty() && g.edges.size() == 2) {
      for (int i = 0; i < 2; ++i)
        if (parallel(g.lightEdge, g.edges[static_cast<std::size_t>(i)])) {
          pairs.insert({g.lightEdge, g.edges[static_cast<std::size_t>(i)]});
          crossings[{g.lightEdge, g.edges[static_cast<std::size_t>(i)]}].push_back(g.edges[static_cast<std::size_t>(1 - i)]);
        }
    } else {
      return std::nullopt;
    }
    if (common) {
      std::set<std::pair<int, int>> both;
      std::set_intersection(common->begin(), common->end(), pairs.begin(), pairs.end(),
                            std::inserter(both, both.begin()));
      common = std::move(both);
    } else {
      common = std::move(pairs);
    }
  }
  if (!common || common->size() != 1) return std::nullopt;
  StripEvent strip{common->begin()->first, common->begin()->second, crossings[*common->begin()]};
  std::sort(strip.crossingEdges.begin(), strip.crossingEdges.end());
  strip.crossingEdges.erase(std::unique(strip.crossingEdges.begin(), strip.crossingEdges.end()), strip.crossingEdges.end());
  return strip;
}

/// The edit across a strip event: e's image moved across E's line.
AspectEditResult editAcrossStrip(const VisibleRegion& from, const Vec3& fromPoint,
                                 const std::vector<const DiscontinuitySurface*>& events, const Light& light,
                                 const AspectEditContext& context, const Vec3& x, const ScenePolygon& receiver) {
  const Vec3& normal = receiver.normal;
  auto refuse = [](Refusal r) { return AspectEditResult{std::nullopt, r}; };
  const std::optional<StripEvent> event = stripEventOf(events, light, context.topology);
  if (!event) return refuse(Refusal::EventKind);
  if (!(norm(x - fromPoint) > 1e3 * context.margin)) return refuse(Refusal::Degenerate);
  const PictureBuilder builder(light, context.frame, context.topology, mirroredLoops(from, light));
  const std::optional<StripPicture> after = builder.strip(*event, x), before = builder.strip(*event, fromPoint);
  if (!after) return refuse(Refusal::Degenerate);
  // Seen from the neighbour's point e's image may lie wholly outside the
  // light, across E's line, where its stretch (and so its picture) is
  // empty: the before-picture is then only the side e's image is on there;
  // the splice still finds the boundary it expects in the neighbour's loops
  // or refuses.
  std::optional<int> beforeSide;
  if (before) {
    if (after->ends != before->ends || after->endFeature != before->endFeature) return refuse(Refusal::Degenerate);
    beforeSide = before->offset > 0 ? 1 : -1;
  } else if (builder.imageOutsideLight(event->occluderEdge, fromPoint)) {
    beforeSide = builder.stripSide(*event, fromPoint);
  }
  if (!beforeSide) return refuse(Refusal::Degenerate);
  const int side = after->offset > 0 ? 1 : -1;
  if (*beforeSide == side) return refuse(Refusal::NotSeparating);
  const std::optional<LocalBoundary> was = stripBoundary(*after, -side), now = stripBoundary(*after, side);
  if (!was || !now) return refuse(Refusal::Degenerate);
  for (const RegionLoop& loop : from.loops)
    for (const Label& label : loop.labels)
      if (label.features.size() != featuresOf(label.kind)) return refuse(Refusal::Degenerate);
  // A strip closed by an edge f crossing it changes only the stretch up to
  // f, and the strip may go on beyond f's object and be seen again there:
  // that stretch changes too, and the crossing that closes it may be on
  // another edge between the faces (its EEE piece ended a hair earlier:
  // session 26, a chair leg of clutter-1000). So with a crossing end the
  // neighbour's region may run along the strip's two lines in one stretch
  // only, the one the picture edits.
  if (after->ends[0] == StripEnd::Crossing || after->ends[1] == StripEnd::Crossing) {
    const int n = static_cast<int>(light.polygon.size());
    int stretches = 0;
    for (const RegionLoop& loop : from.loops) {
      const std::size_t m = loop.labels.size();
      auto onStrip = [&](std::size_t i) {
        const std::optional<Carrier> line = lineBetween(loop.labels[i], loop.labels[(i + 1) % m], n);
        return line && (*line == after->carriers[0] || *line == after->carriers[1]);
      };
      int starts = 0;
      for (std::size_t i = 0; i < m; ++i) starts += onStrip(i) && !onStrip((i + m - 1) % m);
      stretches += starts > 0 ? starts : (m > 0 && onStrip(0));  // (0 starts: all of it or none)
    }
    if (stretches > 1) return refuse(Refusal::Occupied);
  }

  // What changes is the quadrilateral between the two lines along the
  // strip: checked against the scene at x for what the after-picture says
  // of it (inside it is one region, so its middle tells).
  {
    const std::vector<P2> corners(after->quad.begin(), after->quad.end());
    P2 middle;
    for (const P2& c : corners) middle = middle + c * 0.25;
    const SidedLine& eLine = after->lines[1];
    const SidedLine& lLine = after->lines[0];
    const bool lit = (dot2(lLine.g, middle) + lLine.h) * lLine.bad < 0;
    const bool occluded = (dot2(eLine.g, middle) + eLine.h) * eLine.bad > 0;
    ChangedRegion changed(context, builder.chart(), x, receiver);
    for (const DiscontinuitySurface* surface : events) changed.addGenerators(surface->generators);
    changed.addNamedObjects(from);
    if (!changed.holds(corners, lit && !occluded, true)) return refuse(Refusal::Occupied);
  }

  PictureLines lines;
  lines.carriers.assign(after->carriers.begin(), after->carriers.end());
  lines.forward.assign(after->forward.begin(), after->forward.end());
  AspectEditResult edit = splice(from, *was, *now, lines, builder.chart(), light, x, normal);
  edit.strip = edit.aspect.has_value();
  edit.oneSided = edit.strip && !before;
  return edit;
}

}  // namespace

const char* refusalName(AspectEditRefusal refusal) {
  switch (refusal) {
    case Refusal::None: return "none";
    case Refusal::EventKind: return "event_kind";
    case Refusal::Degenerate: return "degenerate";
    case Refusal::NotSeparating: return "not_separating";
    case Refusal::NoMatch: return "no_match";
    case Refusal::Occupied: return "occupied";
    case Refusal::Invalid: return "invalid";
  }
  return "unknown";
}

AspectEditContext::AspectEditContext(const FrameGeometry& frame, const SceneTopology& topology, double sceneSize)
    : frame(frame), topology(topology), sceneSize(sceneSize), margin(1e-9 * sceneSize) {
  for (const TopologyVertex& v : topology.vertices()) {
    std::vector<int>& objects = objectsAt[v.position];
    if (std::find(objects.begin(), objects.end(), v.object) == objects.end()) objects.push_back(v.object);
  }
}

AspectEditResult editAspectAcrossEvent(const VisibleRegion& from, const Vec3& fromPoint,
                                       const DiscontinuitySurface& event, const Light& light,
                                       const AspectEditContext& context, const Vec3& x, const ScenePolygon& receiver) {
  const Vec3& normal = receiver.normal;
  auto refuse = [](Refusal r) { return AspectEditResult{std::nullopt, r}; };
  const PictureBuilder builder(light, context.frame, context.topology, mirroredLoops(from, light));
  // Faces narrower than this (slivers at a contact's end) meet events the
  // doubles of the pictures cannot tell apart.
  if (!(norm(x - fromPoint) > 1e3 * context.margin)) return refuse(Refusal::Degenerate);
  const PictureOrRefusal after = builder.build(event, x), before = builder.build(event, fromPoint);
  if (!after.picture) return refuse(after.refusal);
  if (!before.picture) return refuse(before.refusal);
  if (after.picture->side == before.picture->side) return refuse(Refusal::NotSeparating);
  // Both pictures from the face's point: the event is crossed there, and
  // sides and directions change nowhere between (no other event).
  const std::optional<LocalBoundary> was = localBoundary(*after.picture, before.picture->side);
  const std::optional<LocalBoundary> now = localBoundary(*after.picture, after.picture->side);
  if (!was || !now) return refuse(Refusal::Degenerate);
  const LocalPicture& pic = *after.picture;
  const Chart& chart = builder.chart();
  for (const RegionLoop& loop : from.loops)
    for (const Label& label : loop.labels)
      if (label.features.size() != featuresOf(label.kind)) return refuse(Refusal::Degenerate);

  // What changes is the triangle of the three lines: checked against the scene at x.
  {
    const std::optional<LocalVisibility> seen = LocalVisibility::of(pic, pic.side);
    const std::optional<P2> q1 = meetLines(pic.lines[0], pic.lines[2]), q2 = meetLines(pic.lines[1], pic.lines[2]);
    if (!seen || !q1 || !q2) return refuse(Refusal::Degenerate);
    std::array<P2, 2> canonical;
    for (int i = 0; i < 2; ++i) canonical[i] = pic.rays[i] * (-seen->offset() / dot2(pic.lines[2].g, pic.rays[i]));
    const bool visibleAfter = seen->visible((canonical[0] + canonical[1]) * (1.0 / 3));
    ChangedRegion changed(context, chart, x, receiver);
    changed.addGenerators(event.generators);
    changed.addNamedObjects(from);
    if (!changed.holds({pic.p, *q1, *q2}, visibleAfter)) return refuse(Refusal::Occupied);
  }

  PictureLines lines;
  lines.carriers.assign(pic.carriers.begin(), pic.carriers.end());
  lines.forward = {pic.rays[0], pic.rays[1], perp(pic.lines[2].g)};
  return splice(from, *was, *now, lines, chart, light, x, normal);
}

}  // namespace penumbra

namespace penumbra {

AspectEditResult editAspectAcrossEvents(const VisibleRegion& from, const Vec3& fromPoint,
                                        const std::vector<const DiscontinuitySurface*>& events, const Light& light,
                                        const AspectEditContext& context, const Vec3& x, const ScenePolygon& receiver) {
  if (events.size() == 1) {
    AspectEditResult edit = editAspectAcrossEvent(from, fromPoint, *events.front(), light, context, x, receiver);
    if (edit.aspect || edit.refusal != Refusal::Degenerate) return edit;
    AspectEditResult strip = editAcrossStrip(from, fromPoint, events, light, context, x, receiver);
    return strip.refusal == Refusal::EventKind ? edit : strip;
  }
  return editAcrossStrip(from, fromPoint, events, light, context, x, receiver);
}

}  // namespace penumbra
