#pragma once
// The 3D view of one computed frame: the scene shaded by exact irradiance
// (false colour or grey, scalar bar), the lights, and the debug and
// lighting-engineer layers, each a toggle; an inset renderer showing the
// picked point's backprojection (the visible part of the light). VTK only,
// no Qt: it draws into a vtkRenderWindow it is given.

#include "events/EventStyle.h"
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "ShadowPipeline.h"
#include "SolutionQueries.h"

class vtkPolyData;
class vtkRenderWindow;

namespace penumbra::gui {

/// The toggles, in the order of the views panel.
enum class Layer {
  Edges,            ///< discontinuity-mesh edges by event type
  Surfaces,         ///< discontinuity surfaces (fans to their apex)
  Voxels,           ///< the regular grid, voxels coloured by their surface count
  MotionVolume,     ///< motion volumes of the last update
  ModifiedRegions,  ///< R2d of the last update
  Classification,   ///< umbra / penumbra / lit
  Isolux,           ///< contour lines with labels
  CalculationGrid,  ///< the EN 12464-1 grid points
  Count
};

/// The name a layer has on the command line and in test scripts.
const char* layerName(Layer layer);
/// The layer called `name`; Layer::Count when none is.
Layer layerFromName(const std::string& name);

/// Which surfaces the Surfaces layer shows.
struct SurfaceFilter {
  enum Mode { All, OneLight, Voxel, OneObject } mode = All;
  int lightId = 0;
  /// Voxel: those listed in the picked voxel; OneObject: those with a
  /// generator on the chosen object.
  std::vector<int> surfaceIds;
};


/// Classification colours: umbra, penumbra, lit.
const std::array<std::array<double, 3>, 3>& classificationColours();

/// What a click in the view hit.
struct ViewHit {
  enum Kind { Nothing, Surface, Voxel } kind = Nothing;
  Point3 position{};
  int polygonId = -1;
  int voxel = -1;
};

class SceneView {
 public:
  explicit SceneView(vtkRenderWindow* window);
  ~SceneView();
  SceneView(const SceneView&) = delete;
  SceneView& operator=(const SceneView&) = delete;

  /// Shows a frame (the result's lit mesh should carry `Classification`;
  /// `fans` from surfaceFans()). The camera is framed when `frameCamera`.
  void show(const FrameResult& result, vtkPolyData* fans, bool frameCamera);
  bool hasFrame() const;

  void setLayerVisible(Layer layer, bool visible);
  bool layerVisible(Layer layer) const;
  void setGrey(bool grey);
  void setSurfaceFilter(const SurfaceFilter& filter);
  /// Isolux levels: `count` round values over the frame's range.
  void setIsoluxLevels(int count);
  std::vector<double> isoluxLevels() const;

  void showPick(const PickResult& pick);
  void clearPick();
  void setSelectedVoxel(int voxel);
  /// Outlines the polygons of object `objectId` (the one being moved); -1: none.
  void setSelectedObject(int objectId);
  int selectedObject() const;
  void showCalculationGrid(const CalculationGrid& grid);

  /// The camera from above a corner (azimuth 225, elevation 55 degrees).
  void resetCamera();
  /// What lies under display pixel (x, y) (VTK's origin: bottom left):
  /// voxels when that layer is shown, else the lit mesh.
  ViewHit pick(int x, int y);

  void render();
  /// The render window's pixels as PNG. False when it cannot be written.
  bool saveScreenshot(const std::string& path);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace penumbra::gui
