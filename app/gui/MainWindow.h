#pragma once
// The main window: the 3D view (QVTKOpenGLNativeWidget), a frame slider with
// play and step, the views dock (each debug view a toggle), the inspector
// dock (picked point, picked voxel, calculation grid and its table), a
// status bar with the update timing, a progress bar and Cancel. Every
// computation runs in a worker thread (QtConcurrent) through the filter
// pipeline (ShadowPipeline); the window stays responsive meanwhile.
//
// The public slots are what a person does with the mouse and the menus;
// ScriptRunner calls them for the tests.

#include <QMainWindow>
#include <QString>
#include <memory>

#include "SceneView.h"

namespace penumbra::gui {

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  bool isBusy() const;
  int frameCount() const;
  int currentFrame() const;
  QString sceneFile() const;
  /// The status bar's message (the last update's timing, or an error).
  QString statusText() const;
  /// The inspector's text (picked point or voxel).
  QString inspectorText() const;
  /// The last computation's error ("" when it went well).
  QString lastError() const;
  /// The last calculation grid (ok false before one).
  const CalculationGrid& calculationGrid() const;
  SceneView& view();
  /// The dynamic object the Move keys act on; -1 when none is chosen.
  int selectedObject() const;

 public Q_SLOTS:
  void openScene(const QString& path);
  /// Asks for less (issue 9): light and receiver subsets, the boundaries-only
  /// preview (ShadowPipeline::setMeshingRequest). Call before openScene().
  void setMeshingRequest(const QString& lights, const QString& receivers, bool boundariesOnly);
  void setFrame(int frame);
  void stepForward();
  void stepBack();
  void setPlaying(bool playing);
  /// Chooses the dynamic object the Move keys act on (outlined); -1: none.
  bool selectObject(int objectIndex);
  /// By name, by index, or "none".
  bool selectObjectByName(const QString& name);
  /// Moves dynamic object `objectIndex` off its pose, on top of its earlier
  /// moves: by (dx, dy, dz) metres, turned by `degrees` about z and scaled
  /// by `scaleFactor` about its centre; the shadows follow through the
  /// incremental update (in the worker thread). The offsets stay across
  /// frame changes until Reset pose or another scene.
  bool nudgeObject(int objectIndex, double dx, double dy, double dz, double degrees = 0.0, double scaleFactor = 1.0);
  /// nudgeObject() on the chosen object (the first dynamic one when none is).
  bool nudgeSelectedObject(double dx, double dy, double dz, double degrees = 0.0, double scaleFactor = 1.0);
  /// The chosen object back at its file pose (every object when none is chosen).
  void resetObjectPose();
  void cancelComputation();
  void setLayerVisible(penumbra::gui::Layer layer, bool visible);
  void setSurfaceFilterMode(int mode);
  /// Picks (exact irradiance, backprojection inset) a point on a polygon.
  bool pickPoint(double x, double y, double z, int polygonId);
  /// Picks what lies under a pixel of the 3D view (Qt coordinates).
  bool pickAtPixel(int x, int y);
  bool pickVoxel(int voxel);
  bool computeCalculationGrid(int polygonId, double spacing);
  bool exportGridCsv(const QString& path);
  bool exportMeshVtp(const QString& path);
  bool saveViewScreenshot(const QString& path);
  bool saveWindowScreenshot(const QString& path);
  void resetCamera();

 Q_SIGNALS:
  /// A computation ended (well, with an error, or cancelled).
  void computationFinished(bool ok);

 protected:
  void closeEvent(QCloseEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace penumbra::gui
