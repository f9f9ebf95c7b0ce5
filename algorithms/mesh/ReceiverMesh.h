#pragma once
// The planar discontinuity mesh of one scene polygon (the receiver): a CGAL
// arrangement of exact segments in the polygon's PlaneChart, every edge
// carrying the discontinuity surfaces that produced it, every face an id,
// an aspect (backprojection) id and a modified flag. The arrangement lives
// behind a PIMPL: including this header does not pull in Arrangement_2.
//
// Canonical form. After every public edit no vertex of degree 2 joins two
// collinear edges with identical sources, except the polygon's own
// vertices. The mesh is therefore a function of the set of inserted
// segments alone: inserting A and B then removing B's surface gives the
// same vertices, edges and sources as inserting A alone, which the
// incremental update relies on.
//
// Face ids. Every interior face gets a fresh id (a counter) when it is
// created; a split gives both halves fresh ids (each inherits the parent's
// aspectId), a merge gives the merged face a fresh id (it keeps the aspectId
// of one of the two; modified says to recompute it). A face whose boundary
// or incident sources change keeps its id but is flagged modified; new faces
// are flagged too. The exterior (the unbounded face) has id -1 and is not
// part of the mesh.

#include <cstddef>
#include <functional>
#include <memory>
#include <set>
#include <vector>

#include "events/EventType.h"
#include "geometry/Kernel.h"
#include "geometry/PlaneChart.h"
#include "scene/Scene.h"

namespace penumbra {

/// One discontinuity surface that produced an edge.
struct EdgeSource {
  int surfaceId = -1;  ///< -1 for the polygon outline
  EventType type = EventType::PolygonBoundary;
  int lightId = -1;    ///< -1 for the polygon outline

  bool operator==(const EdgeSource& o) const {
    return surfaceId == o.surfaceId && type == o.type && lightId == o.lightId;
  }
  bool operator!=(const EdgeSource& o) const { return !(*this == o); }
  bool operator<(const EdgeSource& o) const {
    if (surfaceId != o.surfaceId) return surfaceId < o.surfaceId;
    if (type != o.type) return type < o.type;
    return lightId < o.lightId;
  }
};

/// The source of the polygon outline edges.
inline EdgeSource boundarySource() { return {}; }

/// A segment to insert, in chart coordinates.
struct SourcedSegment {
  ExactPoint2 a, b;
  EdgeSource source;
};

/// A face of the mesh, in chart coordinates.
struct MeshFace {
  int faceId = -1;
  int aspectId = -1;
  bool modified = false;
  /// Outer boundary first (counter-clockwise in the chart), then the holes
  /// (clockwise: the face is on the left of every loop). A dangling edge
  /// appears twice in its loop, once each way.
  std::vector<std::vector<ExactPoint2>> boundary;
  /// A point strictly inside the face, exact (the origin when asked for
  /// FaceDetail::BoundaryOnly).
  ExactPoint2 interiorPoint{CGAL::ORIGIN};
};

/// The faces and edge types around a point (ReceiverMesh::neighbourhood).
struct PointNeighbourhood {
  std::vector<int> faceIds;
  std::vector<EventType> edgeTypes;
};

/// What ReceiverMesh::faces computes: the interior points cost about as much
/// as the boundaries' triangulation, so triangulating goes without them.
enum class FaceDetail { WithInteriorPoint, BoundaryOnly };

/// An edge of the mesh, directed from its lexicographically smaller (x, then
/// y) endpoint; left and right are seen along that direction.
struct MeshEdge {
  ExactPoint2 a, b;
  std::vector<EdgeSource> sources;  ///< sorted, no duplicates, never empty
  int leftFaceId = -1, rightFaceId = -1;  ///< -1: outside the polygon
};

class ReceiverMesh {
 public:
  /// Results of locateFace besides a face id.
  static constexpr int kOutside = -1;
  static constexpr int kOnEdgeOrVertex = -2;

  /// The mesh of `polygon` with no discontinuities yet: its outline as
  /// PolygonBoundary edges and one face. The chart is
  /// PlaneChart(polygon.normal, polygon.centroid); the outline vertices are
  /// the chart images of polygon.vertices (exact). The polygon must be
  /// simple with at least 3 distinct vertices (std::invalid_argument else).
  explicit ReceiverMesh(const ScenePolygon& polygon);
  ~ReceiverMesh();
  /// A moved-from mesh may only be destroyed or assigned to.
  ReceiverMesh(ReceiverMesh&&) noexcept;
  ReceiverMesh& operator=(ReceiverMesh&&) noexcept;
  ReceiverMesh(const ReceiverMesh&) = delete;
  ReceiverMesh& operator=(const ReceiverMesh&) = delete;

  int polygonId() const;
  const PlaneChart& chart() const;
  /// The polygon outline in chart coordinates, in the polygon's vertex order.
  const std::vector<ExactPoint2>& outline() const;

  /// Inserts [a, b] clipped to the closed polygon (pieces outside are
  /// dropped, zero-length pieces ignored). Where it overlaps existing edges
  /// their source lists gain `source`. Incremental (zone) insertion: use
  /// insertSegments for many segments at once. source.surfaceId must be
  /// >= 0 (std::invalid_argument else): -1 is the outline's.
  void insertSegment(const ExactPoint2& a, const ExactPoint2& b, const EdgeSource& source);
  /// Inserts many segments: with one sweep over the arrangement when they
  /// are many next to its edges (the initial build: much faster than one by
  /// one), else one by one with the zone algorithm. The result is the same.
  void insertSegments(const std::vector<SourcedSegment>& segments);

  /// Removes `surfaceId` from every edge; edges left without a source are
  /// removed and the mesh brought back to canonical form. Outline edges
  /// keep their boundary source and stay. surfaceId must be >= 0.
  void removeSource(int surfaceId);
  /// Same for several surfaces, with one pass over the edges.
  void removeSources(const std::vector<int>& surfaceIds);

  /// CGAL's arrangement validity plus this class's invariants (canonical
  /// form, non-empty sorted sources, unique face ids). Linear or worse: for
  /// tests and debugging.
  bool isValid() const;
  /// How often an edit had to walk every halfedge to delete outer-CCB
  /// records CGAL left behind (Dcel). The observer deletes them as faces
  /// merge, so this stays 0; a walk costs a tenth of a second on a floor of
  /// a 10,000-polygon scene.
  std::size_t recordSweeps() const;

  /// Counts over the polygon (the outline and what is inside it).
  std::size_t vertexCount() const;
  std::size_t edgeCount() const;
  std::size_t faceCount() const;

  /// The interior faces in ascending id.
  std::vector<MeshFace> faces(FaceDetail detail = FaceDetail::WithInteriorPoint) const;
  /// Fills in the interior points of those of `faces` (ascending id, as
  /// faces() gives them) whose ids are in `faceIds`: what an update needs
  /// for a few faces of a receiver with thousands.
  void addInteriorPoints(std::vector<MeshFace>& faces, const std::set<int>& faceIds) const;
  /// Those of faces() whose ids are in `faceIds`, in ascending id.
  std::vector<MeshFace> faces(const std::set<int>& faceIds, FaceDetail detail) const;
  /// Every interior face's id and the box of its
  /// boundary lifted to world coordinates (liftApprox), in no set order. The
  /// boxes are kept with the faces until an edge of theirs changes: an
  /// update tests every face of a receiver with thousands against the
  /// motion volumes, and builds no boundary for that.
  struct FaceBounds {
    int faceId;
    const Box3& bounds;
  };
  void forEachFaceBounds(const std::function<void(const FaceBounds&)>& visit) const;
  /// The faces sharing an edge with one of `faceIds`, those themselves left out.
  std::set<int> adjacentFaces(const std::set<int>& faceIds) const;
  std::vector<MeshEdge> edges() const;
  /// Those of edges(), in the same order, with a face of `faceIds` on one side.
  std::vector<MeshEdge> edgesOfFaces(const std::set<int>& faceIds) const;
  std::vector<ExactPoint2> vertices() const;

  /// The id of the face containing q, kOutside outside the closed polygon,
  /// kOnEdgeOrVertex exactly on an edge or a vertex.
  int locateFace(const ExactPoint2& q) const;
  /// Where a face's aspect is solved: its interior point in world
  /// coordinates, rounded from the exact value (roundedExactly).
  Vec3 solvePoint(const MeshFace& face) const { return roundedExactly(chart().lift(face.interiorPoint)); }
  /// What touches q: the faces whose closure holds it and the event types of
  /// the edges through it, each ascending without repeats (inside a face:
  /// that face and no types; outside the polygon: nothing).
  PointNeighbourhood neighbourhood(const ExactPoint2& q) const;

  /// Whether a face with this id exists now.
  bool hasFace(int faceId) const;
  /// The opaque aspect (backprojection) id of a face; -1 until set.
  /// std::out_of_range for an unknown face id.
  int aspectId(int faceId) const;
  void setAspectId(int faceId, int aspectId);

  /// Ids of the faces created or changed since the last clearModified(),
  /// ascending.
  std::vector<int> modifiedFaces() const;
  void clearModified();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace penumbra
