#include "MainWindow.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QCloseEvent>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QFutureWatcher>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QKeyEvent>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressBar>
#include <QPointer>
#include <QPushButton>
#include <QScrollArea>
#include <QRegularExpression>
#include <QSlider>
#include <QSpinBox>
#include <QStatusBar>
#include <QTableWidget>
#include <QTextBrowser>
#include <QTimer>
#include <QToolBar>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include <QVTKOpenGLNativeWidget.h>
#include <vtkCallbackCommand.h>
#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkRenderWindowInteractor.h>

#include <cmath>
#include <map>

#include "AccuracyPanel.h"
#include "PenumbraMeshIO.h"
#include "ShadowPipeline.h"
#include "SolutionQueries.h"
#include "ui_ViewsPanel.h"
#include "vtkPenumbraSceneHandle.h"

namespace penumbra::gui {

namespace {

QString seconds(double s) { return QString::number(s, 'f', s < 10 ? 2 : 1) + " s"; }

QString colourSwatch(const std::array<double, 3>& c) {
  return QString("<span style='background-color: rgb(%1,%2,%3)'>&nbsp;&nbsp;&nbsp;&nbsp;</span>")
      .arg(std::lround(255 * c[0]))
      .arg(std::lround(255 * c[1]))
      .arg(std::lround(255 * c[2]));
}

/// What the surfaces output says about one surface.
struct SurfaceInfo {
  int type = -1, light = -1, lightVertex = -1, lightEdge = -1, cutPolygon = -1, pieces = 0;
  int vertices[2] = {-1, -1}, edges[3] = {-1, -1, -1};
};

}  // namespace

struct MainWindow::Impl {
  MainWindow* window;
  ShadowPipeline pipeline;
  QFutureWatcher<FrameResult> watcher;
  Ui::ViewsPanel ui;

  QVTKOpenGLNativeWidget* vtkWidget = nullptr;
  vtkNew<vtkGenericOpenGLRenderWindow> renderWindow;
  std::unique_ptr<SceneView> view;
  vtkNew<vtkCallbackCommand> clickObserver;
  int pressX = 0, pressY = 0;

  QSlider* slider = nullptr;
  QLabel* frameLabel = nullptr;
  QAction* playAction = nullptr;
  QTimer playTimer;
  QLabel* statusLabel = nullptr;
  QProgressBar* progress = nullptr;
  QPushButton* cancelButton = nullptr;
  QTextBrowser* inspector = nullptr;
  QSpinBox* gridPolygon = nullptr;
  QDoubleSpinBox* gridSpacing = nullptr;
  QLabel* gridStats = nullptr;
  QTableWidget* gridTable = nullptr;
  AccuracyPanel* accuracy = nullptr;

  QString file;
  int frame = 0;
  int frameCount = 0;
  bool computing = false;
  bool cancelled = false;
  bool havePending = false;
  bool frameCameraNext = true;
  QString pendingFile;
  int pendingFrame = 0;
  double fullSeconds = -1.0;  ///< the last from-scratch build: the full recompute estimate
  int fullFrame = 0;
  FrameResult last;
  QString lastError;
  CalculationGrid grid;
  bool haveGrid = false;
  bool havePick = false;
  PickResult pick;
  int voxel = -1;
  std::map<int, SurfaceInfo> surfaceInfo;
  /// Dynamic objects moved off their poses (the Move keys and commands);
  /// each change is computed through the incremental update.
  ObjectOffsets offsets;
  std::vector<std::pair<int, std::string>> dynamicObjects;  ///< of the shown scene

  explicit Impl(MainWindow* w) : window(w) {}

  bool busy() const { return computing; }
  /// A frame or an accuracy study being computed: CGAL is built without
  /// thread support (CMakeLists.txt), so the window runs one of them at a
  /// time and touches no geometry itself meanwhile.
  bool geometryBusy() const { return computing || accuracy->isBusy(); }

  void startCompute(const QString& path, int k) {
    if (geometryBusy()) {
      havePending = true;
      pendingFile = path;
      pendingFrame = k;
      return;
    }
    computing = true;
    accuracy->setHeldBack(true);
    cancelled = false;
    progress->setValue(0);
    progress->show();
    cancelButton->show();
    cancelButton->setEnabled(true);
    statusLabel->setText(QString("Computing frame %1 of %2 ...").arg(k).arg(QFileInfo(path).fileName()));
    const std::string fileName = path.toStdString();
    const double tolerance = ui.toleranceSpin->value();
    const bool luminance = ui.luxCheck->isChecked();
    const ObjectOffsets moved = offsets;  // as they are now: a later nudge comes as the next compute
    QPointer<MainWindow> target(window);
    pipeline.clearAbort();
    watcher.setFuture(QtConcurrent::run([this, fileName, k, moved, tolerance, luminance, target]() {
      return pipeline.compute(fileName, k, moved, tolerance, luminance, [target](double value, const char* stage) {
        const QString name = QString::fromUtf8(stage);
        QMetaObject::invokeMethod(
            target.data(),
            [target, value, name]() {
              if (!target) return;
              target->impl_->progress->setValue(static_cast<int>(std::lround(1000 * value)));
              target->impl_->progress->setFormat(name + "  %p%");
            },
            Qt::QueuedConnection);
      });
    }));
  }

  void finished() {
    FrameResult result = watcher.result();
    computing = false;
    // Released once this frame is shown (and a waiting frame started) below.
    struct Release {
      Impl& d;
      ~Release() { d.accuracy->setHeldBack(d.computing); }
    } release{*this};
    progress->hide();
    cancelButton->hide();
    bool ok = result.ok;
    if (result.cancelled) {
      lastError = "cancelled";
      statusLabel->setText(QString("Cancelled: frame %1 was not computed").arg(result.frame));
    } else if (!result.ok) {
      lastError = QString::fromStdString(result.error);
      statusLabel->setText("Error: " + lastError.section('\n', 0, 0));
      if (!window->isHidden() && qEnvironmentVariableIsEmpty("PENUMBRA_GUI_NO_DIALOGS"))
        QMessageBox::warning(window, "Penumbra", lastError);
    } else {
      lastError.clear();
      show(result);
    }
    if (havePending) {
      havePending = false;
      startCompute(pendingFile, pendingFrame);
      return;
    }
    Q_EMIT window->computationFinished(ok);
    if (playAction->isChecked()) playTimer.start(250);
  }

  void show(FrameResult& result) {
    const bool newFile = QString::fromStdString(result.fileName) != file || frameCount != result.frameCount;
    file = QString::fromStdString(result.fileName);
    frame = result.frame;
    frameCount = result.frameCount;
    accuracy->setScene(file, frame);
    if (newFile) view->setSelectedObject(-1);
    if (newFile || result.dynamicObjects != dynamicObjects) fillMoveCombo(result.dynamicObjects);
    addClassification(pipeline.state(), result.litMesh);
    vtkSmartPointer<vtkPolyData> fans = surfaceFans(pipeline.state(), pipeline.sceneHandle(), result.surfaces);
    readSurfaceInfo(result.surfaces);
    statusLabel->setToolTip(QString::fromStdString(result.sceneAnalysis));
    last = result;
    view->show(result, fans, frameCameraNext);
    frameCameraNext = false;
    if (result.fullBuild) {
      fullSeconds = result.solutionSeconds;
      fullFrame = result.frame;
    }
    {
      QSignalBlocker block(slider);
      slider->setRange(0, std::max(0, frameCount - 1));
      slider->setValue(frame);
    }
    frameLabel->setText(QString("frame %1 of %2").arg(frame).arg(frameCount));
    ui.lightSpin->setRange(0, std::max(0, result.lightCount - 1));
    gridPolygon->setRange(0, std::max(0, result.polygonCount - 1));
    window->setWindowTitle(QFileInfo(file).fileName() + " - Penumbra");
    statusLabel->setText(timingText(result));
    if (newFile) {
      haveGrid = false;
      havePick = false;
      voxel = -1;
      view->clearPick();
      view->setSelectedVoxel(-1);
      inspector->setHtml("<p>Click the scene to see the exact irradiance at a point and its backprojection; "
                         "with the voxel grid shown, click a voxel to list its surfaces.</p>");
    }
    // What the inspector shows follows the frame.
    if (havePick) doPick(pick.point, pick.polygonId);
    if (voxel >= 0) doVoxel(voxel);
    if (haveGrid) doGrid(grid.polygonId, gridSpacing->value());
    view->render();
  }

  /// The shown scene's name of object `index` ("object N" when unknown).
  QString objectName(int index) const {
    for (const auto& [i, name] : dynamicObjects)
      if (i == index) return QString::fromStdString(name);
    return QString("object %1").arg(index);
  }

  /// "Frame K" and, for objects moved off their poses, how.
  QString frameText(const FrameResult& r) const {
    QString text = QString("Frame %1").arg(r.frame);
    for (const auto& [object, o] : r.offsets)
      text += QString(", %1 moved by (%2, %3, %4) m, turned %5°, scaled ×%6")
                  .arg(objectName(object))
                  .arg(o.translate[0], 0, 'f', 2)
                  .arg(o.translate[1], 0, 'f', 2)
                  .arg(o.translate[2], 0, 'f', 2)
                  .arg(o.rotateZDegrees, 0, 'g', 4)
                  .arg(o.scale, 0, 'f', 3);
    return text;
  }

  void fillMoveCombo(const std::vector<std::pair<int, std::string>>& objects) {
    const int selected = view->selectedObject();
    dynamicObjects = objects;
    QSignalBlocker block(ui.moveObjectCombo);
    ui.moveObjectCombo->clear();
    ui.moveObjectCombo->addItem("(no object selected)", -1);
    int keep = 0;
    for (const auto& [index, name] : objects) {
      ui.moveObjectCombo->addItem(QString("%1 (object %2)").arg(QString::fromStdString(name)).arg(index), index);
      if (index == selected) keep = ui.moveObjectCombo->count() - 1;
    }
    ui.moveObjectCombo->setCurrentIndex(keep);
    ui.moveGroup->setEnabled(!objects.empty());
    view->setSelectedObject(keep > 0 ? selected : -1);
  }

  QString timingText(const FrameResult& r) const {
    if (r.fullBuild)
      return QString("%1 computed from scratch in %2 (mesh and backprojections %3)")
          .arg(frameText(r))
          .arg(seconds(r.pipelineSeconds))
          .arg(seconds(r.solutionSeconds));
    const QString estimate = fullSeconds >= 0
                                 ? QString("full recompute ~%1 (frame %2 from scratch)").arg(seconds(fullSeconds)).arg(fullFrame)
                                 : QString("full recompute time unknown");
    if (!r.changed)
      return QString("%1: nothing to update (display %2) | %3").arg(frameText(r)).arg(seconds(r.pipelineSeconds)).arg(estimate);
    if (r.incremental)
      return QString("%1: incremental update %2 | %3 | %4 faces modified, %5 re-evaluated")
          .arg(frameText(r))
          .arg(seconds(r.solutionSeconds))
          .arg(estimate)
          .arg(r.facesModified)
          .arg(r.facesReevaluated);
    return QString("%1: update %2, not incremental (%3) | %4")
        .arg(frameText(r))
        .arg(seconds(r.solutionSeconds))
        .arg(QString::fromStdString(r.reason))
        .arg(estimate);
  }

  void readSurfaceInfo(vtkPolyData* surfaces) {
    surfaceInfo.clear();
    vtkCellData* cd = surfaces->GetCellData();
    vtkDataArray* ids = cd->GetArray("SurfaceId");
    vtkDataArray* types = cd->GetArray("EventType");
    vtkDataArray* lights = cd->GetArray("LightId");
    vtkDataArray* lv = cd->GetArray("LightVertex");
    vtkDataArray* le = cd->GetArray("LightEdge");
    vtkDataArray* gv = cd->GetArray("GeneratorVertices");
    vtkDataArray* ge = cd->GetArray("GeneratorEdges");
    vtkDataArray* cut = cd->GetArray("CutPolygon");
    if (!ids || !types || !lights || !lv || !le || !gv || !ge) return;
    for (vtkIdType c = 0; c < surfaces->GetNumberOfCells(); ++c) {
      SurfaceInfo& s = surfaceInfo[static_cast<int>(ids->GetTuple1(c))];
      ++s.pieces;
      s.type = static_cast<int>(types->GetTuple1(c));
      s.light = static_cast<int>(lights->GetTuple1(c));
      s.lightVertex = static_cast<int>(lv->GetTuple1(c));
      s.lightEdge = static_cast<int>(le->GetTuple1(c));
      s.cutPolygon = cut ? static_cast<int>(cut->GetTuple1(c)) : -1;
      for (int k = 0; k < 2; ++k) s.vertices[k] = static_cast<int>(gv->GetComponent(c, k));
      for (int k = 0; k < 3; ++k) s.edges[k] = static_cast<int>(ge->GetComponent(c, k));
    }
  }

  QString units() const { return last.luminance ? "lux" : "W/m²"; }

  bool doPick(const Point3& p, int polygonId) {
    pick = gui::pickPoint(pipeline.state(), pipeline.sceneHandle(), p, polygonId);
    havePick = pick.ok;
    if (!pick.ok) {
      inspector->setHtml("<p>Pick: " + QString::fromStdString(pick.error).toHtmlEscaped() + "</p>");
      view->clearPick();
      return false;
    }
    view->showPick(pick);
    QString html = QString("<h3>Point on polygon %1</h3><p>(%2, %3, %4) m, frame %5</p>"
                           "<p><b>E = %6 %7</b> (exact)</p>")
                       .arg(pick.polygonId)
                       .arg(p[0], 0, 'f', 4)
                       .arg(p[1], 0, 'f', 4)
                       .arg(p[2], 0, 'f', 4)
                       .arg(frame)
                       .arg(pick.irradiance, 0, 'g', 8)
                       .arg(units());
    html += pick.fromFaceAspect
                ? QString("<p>Backprojection of mesh face %1, rebuilt at the point.</p>").arg(pick.meshFaceId)
                : QString("<p>On a mesh edge or vertex: visible part from the reference clipping.</p>");
    html += "<table>";
    for (const LightAspect& a : pick.lights) {
      int holes = 0;
      for (bool h : a.holes) holes += h ? 1 : 0;
      html += QString("<tr><td>light %1:&nbsp;</td><td>%2 %3,&nbsp;</td><td>%4 loop(s), %5 hole(s)</td></tr>")
                  .arg(a.lightId)
                  .arg(a.irradiance, 0, 'g', 6)
                  .arg(units())
                  .arg(a.visibleLoops.size())
                  .arg(holes);
    }
    html += "</table>";
    inspector->setHtml(html);
    return true;
  }

  bool doVoxel(int v) {
    if (last.grid == nullptr || v < 0 || v >= last.grid->GetNumberOfCells()) return false;
    voxel = v;
    view->setSelectedVoxel(v);
    const std::vector<int> ids = surfacesInVoxel(pipeline.state(), v);
    int dims[3];
    last.grid->GetDimensions(dims);
    const int nx = dims[0] - 1, ny = dims[1] - 1;
    const int i = v % nx, j = (v / nx) % ny, k = v / (nx * ny);
    vtkDataArray* polygons = last.grid->GetCellData()->GetArray("PolygonCount");
    QString html = QString("<h3>Voxel %1 (%2, %3, %4)</h3><p>%5 polygons, %6 surfaces listed</p>")
                       .arg(v)
                       .arg(i)
                       .arg(j)
                       .arg(k)
                       .arg(polygons ? static_cast<int>(polygons->GetTuple1(v)) : -1)
                       .arg(ids.size());
    html += "<table><tr><th>id</th><th>type</th><th>light</th><th>generators</th><th>pieces</th></tr>";
    std::size_t shown = 0;
    for (int id : ids) {
      if (++shown > 300) {
        html += QString("<tr><td colspan=5>... %1 more</td></tr>").arg(ids.size() - 300);
        break;
      }
      auto it = surfaceInfo.find(id);
      if (it == surfaceInfo.end()) {
        html += QString("<tr><td>%1</td><td colspan=4>hidden (no visible piece)</td></tr>").arg(id);
        continue;
      }
      const SurfaceInfo& s = it->second;
      QString generators;
      if (s.cutPolygon >= 0) {  // the light's cut by a polygon crossing it, or an end of that cut
        generators += s.lightVertex >= 0 ? QString("end %1 of the light's cut by polygon %2 ").arg(s.lightVertex).arg(s.cutPolygon)
                                         : QString("the light's cut by polygon %1 ").arg(s.cutPolygon);
      } else {
        if (s.lightVertex >= 0) generators += QString("light vertex %1 ").arg(s.lightVertex);
        if (s.lightEdge >= 0) generators += QString("light edge %1 ").arg(s.lightEdge);
      }
      for (int x : s.vertices)
        if (x >= 0) generators += QString("v%1 ").arg(x);
      for (int x : s.edges)
        if (x >= 0) generators += QString("e%1 ").arg(x);
      const int type = std::clamp(s.type, 0, 6);
      html += QString("<tr><td>%1</td><td>%2 %3</td><td>%4</td><td>%5</td><td>%6</td></tr>")
                  .arg(id)
                  .arg(colourSwatch(eventStyles()[static_cast<std::size_t>(type)].colour))
                  .arg(eventStyles()[static_cast<std::size_t>(type)].label)
                  .arg(s.light)
                  .arg(generators.trimmed())
                  .arg(s.pieces);
    }
    html += "</table>";
    inspector->setHtml(html);
    applySurfaceFilter();
    return true;
  }

  void applySurfaceFilter() {
    SurfaceFilter filter;
    filter.mode = static_cast<SurfaceFilter::Mode>(ui.surfaceModeCombo->currentIndex());
    // One spin box at a time (the dock keeps its width): the object's for
    // "generated by one object", else the light's.
    ui.objectSpin->setVisible(filter.mode == SurfaceFilter::OneObject);
    ui.lightSpin->setVisible(filter.mode != SurfaceFilter::OneObject);
    filter.lightId = ui.lightSpin->value();
    if (filter.mode == SurfaceFilter::Voxel && voxel >= 0) filter.surfaceIds = surfacesInVoxel(pipeline.state(), voxel);
    if (filter.mode == SurfaceFilter::OneObject)
      filter.surfaceIds = surfacesOfObject(pipeline.state(), ui.objectSpin->value());
    view->setSurfaceFilter(filter);
  }

  bool doGrid(int polygonId, double spacing) {
    grid = gui::calculationGrid(pipeline.state(), pipeline.sceneHandle(), polygonId, spacing);
    haveGrid = grid.ok;
    gridTable->clear();
    if (!grid.ok) {
      gridStats->setText("Grid: " + QString::fromStdString(grid.error));
      gridTable->setRowCount(0);
      gridTable->setColumnCount(0);
      return false;
    }
    gridStats->setText(QString("Polygon %1, frame %2: %3 points, %4 x %5 cells of %6 x %7 m (p = %8 m)\n"
                               "Ē = %9 %10   Emin = %11   Emax = %12   U₀ = Emin/Ē = %13")
                           .arg(grid.polygonId)
                           .arg(frame)
                           .arg(grid.points.size())
                           .arg(grid.columns)
                           .arg(grid.rows)
                           .arg(grid.cellWidth, 0, 'f', 3)
                           .arg(grid.cellHeight, 0, 'f', 3)
                           .arg(grid.spacing, 0, 'f', 3)
                           .arg(grid.mean, 0, 'g', 5)
                           .arg(units())
                           .arg(grid.minimum, 0, 'g', 5)
                           .arg(grid.maximum, 0, 'g', 5)
                           .arg(grid.uniformity, 0, 'f', 3));
    gridTable->setRowCount(grid.rows);
    gridTable->setColumnCount(grid.columns);
    // Row 0 of the grid (minimum v) at the bottom, as on a plan.
    for (const CalculationGrid::Point& p : grid.points) {
      auto* item = new QTableWidgetItem(QString::number(p.value, 'f', p.value < 10 ? 2 : 1));
      item->setTextAlignment(Qt::AlignRight | Qt::AlignVCenter);
      item->setToolTip(QString("(%1, %2, %3)").arg(p.position[0]).arg(p.position[1]).arg(p.position[2]));
      gridTable->setItem(grid.rows - 1 - p.row, p.column, item);
    }
    QStringList rowNames;
    for (int r = grid.rows - 1; r >= 0; --r) rowNames << QString::number(r);
    gridTable->setVerticalHeaderLabels(rowNames);
    gridTable->resizeColumnsToContents();
    view->showCalculationGrid(grid);
    return true;
  }

  void onInteractorClick(int x, int y) {
    if (geometryBusy()) {
      statusLabel->setText(computing ? "Busy: the solution is being updated; pick again when it is done"
                                     : "Busy: the accuracy study is running; pick again when it is done");
      return;
    }
    const ViewHit hit = view->pick(x, y);
    if (hit.kind == ViewHit::Voxel) doVoxel(hit.voxel);
    else if (hit.kind == ViewHit::Surface) doPick(hit.position, hit.polygonId);
    view->render();
  }
};

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent), impl_(std::make_unique<Impl>(this)) {
  Impl& d = *impl_;
  setWindowTitle("Penumbra");

  // --- The 3D view.
  d.vtkWidget = new QVTKOpenGLNativeWidget(this);
  d.vtkWidget->setRenderWindow(d.renderWindow);
  setCentralWidget(d.vtkWidget);
  d.view = std::make_unique<SceneView>(d.renderWindow);
  d.clickObserver->SetClientData(&d);
  d.clickObserver->SetCallback([](vtkObject* caller, unsigned long event, void* self, void*) {
    auto* impl = static_cast<Impl*>(self);
    auto* interactor = vtkRenderWindowInteractor::SafeDownCast(caller);
    int x = 0, y = 0;
    interactor->GetEventPosition(x, y);
    if (event == vtkCommand::LeftButtonPressEvent) {
      impl->pressX = x;
      impl->pressY = y;
    } else if (std::abs(x - impl->pressX) + std::abs(y - impl->pressY) <= 3) {
      impl->onInteractorClick(x, y);  // a click, not a drag of the camera
    }
  });
  d.renderWindow->GetInteractor()->AddObserver(vtkCommand::LeftButtonPressEvent, d.clickObserver);
  d.renderWindow->GetInteractor()->AddObserver(vtkCommand::LeftButtonReleaseEvent, d.clickObserver);

  // --- Menus.
  QMenu* fileMenu = menuBar()->addMenu("&File");
  fileMenu->addAction("&Open scene...", this, [this]() {
    const QString path = QFileDialog::getOpenFileName(this, "Open scene", QFileInfo(impl_->file).absolutePath(),
                                                      "Penumbra scenes (*.scene.json);;All files (*)");
    if (!path.isEmpty()) openScene(path);
  }, QKeySequence::Open);
  fileMenu->addAction("Export mesh (.vtp)...", this, [this]() {
    const QString path = QFileDialog::getSaveFileName(this, "Export mesh", "frame.vtp", "VTK PolyData (*.vtp)");
    if (!path.isEmpty()) exportMeshVtp(path);
  });
  fileMenu->addAction("Export calculation grid (CSV)...", this, [this]() {
    const QString path = QFileDialog::getSaveFileName(this, "Export grid", "grid.csv", "CSV (*.csv)");
    if (!path.isEmpty()) exportGridCsv(path);
  });
  fileMenu->addAction("Screenshot (PNG)...", this, [this]() {
    const QString path = QFileDialog::getSaveFileName(this, "Screenshot", "penumbra.png", "PNG (*.png)");
    if (!path.isEmpty()) saveViewScreenshot(path);
  });
  fileMenu->addSeparator();
  fileMenu->addAction("&Quit", this, &QWidget::close, QKeySequence::Quit);
  QMenu* viewMenu = menuBar()->addMenu("&View");
  viewMenu->addAction("Reset camera", this, &MainWindow::resetCamera, QKeySequence("R"));
  // Read-only: what the scene analysis found for this frame and what was skipped (issue 9).
  viewMenu->addAction("Scene analysis...", this, [this]() {
    QMessageBox::information(this, "Scene analysis", QString::fromStdString(impl_->last.sceneAnalysis));
  });
  // The Move keys act on the object chosen in the Views dock (the first
  // dynamic object when none is): 2 cm, 5 degrees, 5 % a press.
  QMenu* moveMenu = menuBar()->addMenu("&Move");
  struct MoveKey {
    const char* text;
    QList<QKeySequence> keys;
    double dx, dy, dz, degrees, scale;
  };
  const MoveKey moveKeys[] = {
      {"Move +x (2 cm)", {QKeySequence("Shift+Right")}, 0.02, 0, 0, 0, 1},
      {"Move -x", {QKeySequence("Shift+Left")}, -0.02, 0, 0, 0, 1},
      {"Move +y", {QKeySequence("Shift+Up")}, 0, 0.02, 0, 0, 1},
      {"Move -y", {QKeySequence("Shift+Down")}, 0, -0.02, 0, 0, 1},
      {"Move up (+z)", {QKeySequence("PgUp")}, 0, 0, 0.02, 0, 1},
      {"Move down (-z)", {QKeySequence("PgDown")}, 0, 0, -0.02, 0, 1},
      {"Turn +5° about z", {QKeySequence("]")}, 0, 0, 0, 5, 1},
      {"Turn -5° about z", {QKeySequence("[")}, 0, 0, 0, -5, 1},
      {"Scale up 5 %", {QKeySequence("+"), QKeySequence("=")}, 0, 0, 0, 0, 1.05},
      {"Scale down 5 %", {QKeySequence("-")}, 0, 0, 0, 0, 1 / 1.05}};
  for (const MoveKey& key : moveKeys) {
    QAction* action = moveMenu->addAction(key.text);
    action->setShortcuts(key.keys);
    const MoveKey k = key;
    connect(action, &QAction::triggered, this, [this, k]() { nudgeSelectedObject(k.dx, k.dy, k.dz, k.degrees, k.scale); });
  }
  moveMenu->addSeparator();
  moveMenu->addAction("Reset pose", this, &MainWindow::resetObjectPose, QKeySequence("Home"));

  // --- Frames.
  QToolBar* frames = addToolBar("Frames");
  frames->setObjectName("frames");
  frames->addAction(style()->standardIcon(QStyle::SP_MediaSkipBackward), "Step back", this, &MainWindow::stepBack);
  d.playAction = frames->addAction(style()->standardIcon(QStyle::SP_MediaPlay), "Play");
  d.playAction->setCheckable(true);
  connect(d.playAction, &QAction::toggled, this, &MainWindow::setPlaying);
  frames->addAction(style()->standardIcon(QStyle::SP_MediaSkipForward), "Step", this, &MainWindow::stepForward);
  d.slider = new QSlider(Qt::Horizontal);
  d.slider->setRange(0, 0);
  d.slider->setPageStep(1);
  d.slider->setMinimumWidth(160);
  frames->addWidget(d.slider);
  d.frameLabel = new QLabel("no scene");
  d.frameLabel->setMinimumWidth(90);
  frames->addWidget(d.frameLabel);
  connect(d.slider, &QSlider::valueChanged, this, &MainWindow::setFrame);
  d.playTimer.setSingleShot(true);
  connect(&d.playTimer, &QTimer::timeout, this, [this]() {
    if (!impl_->playAction->isChecked() || impl_->frameCount < 2) return;
    setFrame((impl_->frame + 1) % impl_->frameCount);
  });

  // --- Views dock.
  auto* panel = new QWidget;
  d.ui.setupUi(panel);
  auto* viewsDock = new QDockWidget("Views", this);
  viewsDock->setObjectName("views");
  // Scrollable, so that the window can be small (the tests' fixed size).
  auto* scroll = new QScrollArea;
  scroll->setWidget(panel);
  scroll->setWidgetResizable(true);
  scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
  scroll->setMinimumWidth(panel->sizeHint().width() + 20);
  viewsDock->setWidget(scroll);
  addDockWidget(Qt::RightDockWidgetArea, viewsDock);
  const std::pair<QCheckBox*, Layer> toggles[] = {
      {d.ui.edgesCheck, Layer::Edges},
      {d.ui.surfacesCheck, Layer::Surfaces},
      {d.ui.voxelsCheck, Layer::Voxels},
      {d.ui.motionVolumeCheck, Layer::MotionVolume},
      {d.ui.modifiedRegionsCheck, Layer::ModifiedRegions},
      {d.ui.classificationCheck, Layer::Classification},
      {d.ui.isoluxCheck, Layer::Isolux},
      {d.ui.gridCheck, Layer::CalculationGrid}};
  for (const auto& [box, layer] : toggles) {
    box->setObjectName(QString("layer-") + layerName(layer));
    const Layer l = layer;
    connect(box, &QCheckBox::toggled, this, [this, l](bool on) {
      impl_->view->setLayerVisible(l, on);
      impl_->view->render();
    });
  }
  {
    QString legend;
    for (const EventStyle& e : eventStyles()) legend += colourSwatch(e.colour) + "&nbsp;" + e.label + "<br>";
    d.ui.legendLabel->setText("<small>" + legend + "</small>");
    const char* names[] = {"umbra", "penumbra", "lit"};
    QString classes;
    for (int i = 0; i < 3; ++i)
      classes += colourSwatch(classificationColours()[static_cast<std::size_t>(i)]) + "&nbsp;" + names[i] + "&nbsp;&nbsp;";
    d.ui.classLegendLabel->setText("<small>" + classes + "</small>");
  }
  connect(d.ui.moveObjectCombo, qOverload<int>(&QComboBox::currentIndexChanged), this, [this](int item) {
    impl_->view->setSelectedObject(impl_->ui.moveObjectCombo->itemData(item).toInt());
    impl_->view->render();
  });
  connect(d.ui.resetPoseButton, &QPushButton::clicked, this, &MainWindow::resetObjectPose);
  d.ui.moveObjectCombo->addItem("(no scene)", -1);
  d.ui.moveGroup->setEnabled(false);
  connect(d.ui.greyCheck, &QCheckBox::toggled, this, [this](bool grey) {
    impl_->view->setGrey(grey);
    impl_->view->render();
  });
  connect(d.ui.surfaceModeCombo, qOverload<int>(&QComboBox::currentIndexChanged), this,
          &MainWindow::setSurfaceFilterMode);
  connect(d.ui.lightSpin, qOverload<int>(&QSpinBox::valueChanged), this, [this](int) {
    impl_->applySurfaceFilter();
    impl_->view->render();
  });
  connect(d.ui.objectSpin, qOverload<int>(&QSpinBox::valueChanged), this, [this](int) {
    impl_->applySurfaceFilter();
    impl_->view->render();
  });
  connect(d.ui.isoluxSpin, qOverload<int>(&QSpinBox::valueChanged), this, [this](int n) {
    impl_->view->setIsoluxLevels(n);
    impl_->view->render();
  });
  auto recompute = [this]() {
    if (!impl_->file.isEmpty()) impl_->startCompute(impl_->file, impl_->frame);
  };
  connect(d.ui.luxCheck, &QCheckBox::toggled, this, recompute);
  connect(d.ui.toleranceSpin, qOverload<double>(&QDoubleSpinBox::valueChanged), this, recompute);

  // --- Inspector dock.
  auto* inspectorPanel = new QWidget;
  auto* inspectorLayout = new QVBoxLayout(inspectorPanel);
  d.inspector = new QTextBrowser;
  d.inspector->setMinimumHeight(80);
  inspectorLayout->addWidget(d.inspector, 2);
  auto* gridForm = new QFormLayout;
  d.gridPolygon = new QSpinBox;
  d.gridSpacing = new QDoubleSpinBox;
  d.gridSpacing->setDecimals(3);
  d.gridSpacing->setRange(0.0, 10.0);
  d.gridSpacing->setSingleStep(0.05);
  d.gridSpacing->setSpecialValueText("EN 12464-1");
  d.gridSpacing->setSuffix(" m");
  auto* gridButton = new QPushButton("Compute grid");
  auto* gridRow = new QHBoxLayout;
  gridRow->addWidget(d.gridPolygon);
  gridRow->addWidget(d.gridSpacing);
  gridRow->addWidget(gridButton);
  gridForm->addRow("Grid on polygon / spacing", gridRow);
  inspectorLayout->addLayout(gridForm);
  d.gridStats = new QLabel("Calculation grid: choose a polygon (a picked point sets it)");
  d.gridStats->setWordWrap(true);
  inspectorLayout->addWidget(d.gridStats);
  d.gridTable = new QTableWidget;
  d.gridTable->horizontalHeader()->setDefaultSectionSize(48);
  d.gridTable->setEditTriggers(QAbstractItemView::NoEditTriggers);
  d.gridTable->setMinimumHeight(60);
  inspectorLayout->addWidget(d.gridTable, 3);
  connect(gridButton, &QPushButton::clicked, this, [this]() {
    computeCalculationGrid(impl_->gridPolygon->value(), impl_->gridSpacing->value());
  });
  auto* inspectorDock = new QDockWidget("Inspector", this);
  inspectorDock->setObjectName("inspector");
  inspectorDock->setWidget(inspectorPanel);
  // Both docks on the right, one above the other: the 3D view keeps the width.
  addDockWidget(Qt::RightDockWidgetArea, inspectorDock);
  splitDockWidget(viewsDock, inspectorDock, Qt::Vertical);
  d.inspector->setMinimumWidth(260);

  // --- Accuracy dock (hidden until View > Accuracy study): the study on demand.
  d.accuracy = new AccuracyPanel;
  d.accuracy->setObjectName("accuracy");
  auto* accuracyDock = new QDockWidget("Accuracy study", this);
  accuracyDock->setObjectName("accuracy-dock");
  accuracyDock->setWidget(d.accuracy);
  addDockWidget(Qt::BottomDockWidgetArea, accuracyDock);
  accuracyDock->hide();
  QAction* accuracyAction = accuracyDock->toggleViewAction();
  accuracyAction->setText("Accuracy study");
  accuracyAction->setShortcut(QKeySequence("Ctrl+Shift+A"));
  viewMenu->addAction(accuracyAction);
  viewMenu->addAction("Compute accuracy study", this, [accuracyDock, this]() {
    accuracyDock->show();
    impl_->accuracy->compute();
  }, QKeySequence("Ctrl+Alt+A"));
  connect(d.accuracy, &AccuracyPanel::studyFinished, this, [this](bool ok) {
    impl_->statusLabel->setText(ok ? "Accuracy study: " + impl_->accuracy->summaryText()
                                   : "Accuracy study did not finish");
    Q_EMIT computationFinished(ok);
    if (impl_->havePending && !impl_->geometryBusy()) {  // a frame asked for during the study
      impl_->havePending = false;
      impl_->startCompute(impl_->pendingFile, impl_->pendingFrame);
    }
  });

  // --- Status bar.
  d.statusLabel = new QLabel("No scene");
  d.statusLabel->setObjectName("timing");
  statusBar()->addWidget(d.statusLabel, 1);
  d.progress = new QProgressBar;
  d.progress->setRange(0, 1000);
  d.progress->setMaximumWidth(320);
  d.progress->setTextVisible(true);
  d.progress->hide();
  statusBar()->addPermanentWidget(d.progress);
  d.cancelButton = new QPushButton("Cancel");
  d.cancelButton->hide();
  statusBar()->addPermanentWidget(d.cancelButton);
  connect(d.cancelButton, &QPushButton::clicked, this, &MainWindow::cancelComputation);

  connect(&d.watcher, &QFutureWatcher<FrameResult>::finished, this, [this]() { impl_->finished(); });
}

MainWindow::~MainWindow() {
  // The worker must not outlive the pipeline it runs.
  if (impl_->computing) {
    impl_->pipeline.requestAbort();
    impl_->watcher.waitForFinished();
  }
}

bool MainWindow::isBusy() const { return impl_->busy() || impl_->accuracy->isBusy(); }
int MainWindow::frameCount() const { return impl_->frameCount; }
int MainWindow::currentFrame() const { return impl_->frame; }
QString MainWindow::sceneFile() const { return impl_->file; }
QString MainWindow::statusText() const { return impl_->statusLabel->text(); }
void MainWindow::setMeshingRequest(const QString& lights, const QString& receivers, bool boundariesOnly) {
  impl_->pipeline.setMeshingRequest(lights.toStdString(), receivers.toStdString(), boundariesOnly);
}

QString MainWindow::inspectorText() const { return impl_->inspector->toPlainText(); }
QString MainWindow::lastError() const { return impl_->lastError; }
const CalculationGrid& MainWindow::calculationGrid() const { return impl_->grid; }
SceneView& MainWindow::view() { return *impl_->view; }

void MainWindow::openScene(const QString& path) {
  impl_->frameCameraNext = true;
  impl_->offsets.clear();  // they name the objects of the scene shown
  impl_->startCompute(path, 0);
}

void MainWindow::setFrame(int frame) {
  if (impl_->file.isEmpty()) return;
  impl_->startCompute(impl_->file, std::clamp(frame, 0, std::max(0, impl_->frameCount - 1)));
}

void MainWindow::stepForward() {
  if (impl_->frameCount > 0) setFrame(std::min(impl_->frame + 1, impl_->frameCount - 1));
}

void MainWindow::stepBack() {
  if (impl_->frameCount > 0) setFrame(std::max(impl_->frame - 1, 0));
}

int MainWindow::selectedObject() const { return impl_->view->selectedObject(); }

bool MainWindow::selectObject(int objectIndex) {
  Impl& d = *impl_;
  const int item = d.ui.moveObjectCombo->findData(objectIndex);
  if (item < 0) {
    d.statusLabel->setText(QString("Move: object %1 is not a dynamic object of the scene").arg(objectIndex));
    return false;
  }
  d.ui.moveObjectCombo->setCurrentIndex(item);
  return true;
}

bool MainWindow::selectObjectByName(const QString& name) {
  for (const auto& [index, objectName] : impl_->dynamicObjects)
    if (QString::fromStdString(objectName) == name) return selectObject(index);
  bool number = false;
  const int index = name.toInt(&number);
  if (number) return selectObject(index);
  if (name == "none") return selectObject(-1);
  impl_->statusLabel->setText("Move: no dynamic object '" + name + "'");
  return false;
}

bool MainWindow::nudgeObject(int objectIndex, double dx, double dy, double dz, double degrees, double scaleFactor) {
  Impl& d = *impl_;
  if (d.file.isEmpty() || objectIndex < 0 || !selectObject(objectIndex)) return false;
  if (!(scaleFactor > 0.0)) {
    d.statusLabel->setText("Move: the scale factor must be positive");
    return false;
  }
  ObjectOffset& o = d.offsets[objectIndex];
  // Rounded (to a nanometre, a nano-degree): steps that cancel give back the
  // file's pose exactly.
  auto round9 = [](double v) { return std::round(v * 1e9) / 1e9; };
  o.translate = {round9(o.translate[0] + dx), round9(o.translate[1] + dy), round9(o.translate[2] + dz)};
  o.rotateZDegrees = round9(std::fmod(o.rotateZDegrees + degrees, 360.0));
  o.scale = round9(o.scale * scaleFactor);
  if (o.isIdentity()) d.offsets.erase(objectIndex);
  d.startCompute(d.file, d.frame);
  return true;
}

bool MainWindow::nudgeSelectedObject(double dx, double dy, double dz, double degrees, double scaleFactor) {
  Impl& d = *impl_;
  int object = d.view->selectedObject();
  if (object < 0) {
    if (d.dynamicObjects.empty()) {
      d.statusLabel->setText("Move: the scene has no dynamic object");
      return false;
    }
    object = d.dynamicObjects.front().first;
  }
  return nudgeObject(object, dx, dy, dz, degrees, scaleFactor);
}

void MainWindow::resetObjectPose() {
  Impl& d = *impl_;
  const int object = d.view->selectedObject();
  const std::size_t removed = object >= 0 ? d.offsets.erase(object) : d.offsets.size();
  if (object < 0) d.offsets.clear();
  if (removed > 0 && !d.file.isEmpty()) d.startCompute(d.file, d.frame);
}

void MainWindow::setPlaying(bool playing) {
  QSignalBlocker block(impl_->playAction);
  impl_->playAction->setChecked(playing);
  impl_->playAction->setIcon(style()->standardIcon(playing ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
  if (playing && !impl_->computing) impl_->playTimer.start(0);
}

void MainWindow::cancelComputation() {
  if (!impl_->computing) return;
  impl_->havePending = false;
  impl_->pipeline.requestAbort();
  impl_->cancelButton->setEnabled(false);
  impl_->statusLabel->setText("Cancelling: the filters stop at their next check ...");
}

void MainWindow::setLayerVisible(Layer layer, bool visible) {
  if (auto* box = findChild<QCheckBox*>(QString("layer-") + layerName(layer))) box->setChecked(visible);
}

void MainWindow::setSurfaceFilterMode(int mode) {
  if (impl_->ui.surfaceModeCombo->currentIndex() != mode) impl_->ui.surfaceModeCombo->setCurrentIndex(mode);
  impl_->applySurfaceFilter();
  impl_->view->render();
}

bool MainWindow::pickPoint(double x, double y, double z, int polygonId) {
  if (impl_->geometryBusy()) return false;
  const bool ok = impl_->doPick({x, y, z}, polygonId);
  impl_->view->render();
  return ok;
}

bool MainWindow::pickAtPixel(int x, int y) {
  if (impl_->geometryBusy()) return false;
  const double ratio = impl_->vtkWidget->devicePixelRatioF();
  const ViewHit hit = impl_->view->pick(static_cast<int>(x * ratio),
                                        static_cast<int>((impl_->vtkWidget->height() - 1 - y) * ratio));
  bool ok = false;
  if (hit.kind == ViewHit::Voxel) ok = impl_->doVoxel(hit.voxel);
  else if (hit.kind == ViewHit::Surface) ok = impl_->doPick(hit.position, hit.polygonId);
  if (ok && hit.kind == ViewHit::Surface) impl_->gridPolygon->setValue(hit.polygonId);
  impl_->view->render();
  return ok;
}

bool MainWindow::pickVoxel(int voxel) {
  if (impl_->geometryBusy()) return false;
  const bool ok = impl_->doVoxel(voxel);
  impl_->view->render();
  return ok;
}

bool MainWindow::computeCalculationGrid(int polygonId, double spacing) {
  if (impl_->geometryBusy()) return false;
  impl_->gridPolygon->setValue(polygonId);
  impl_->gridSpacing->setValue(spacing);
  const bool ok = impl_->doGrid(polygonId, spacing);
  impl_->view->render();
  return ok;
}

bool MainWindow::exportGridCsv(const QString& path) {
  if (!impl_->haveGrid) {
    impl_->statusLabel->setText("Export: no calculation grid yet");
    return false;
  }
  std::string error;
  if (!writeGridCsv(impl_->grid, path.toStdString(), error)) {
    impl_->statusLabel->setText("Export: " + QString::fromStdString(error));
    return false;
  }
  impl_->statusLabel->setText("Wrote " + path);
  return true;
}

bool MainWindow::exportMeshVtp(const QString& path) {
  if (impl_->last.litMesh == nullptr) return false;
  QString edges = path;
  edges.replace(QRegularExpression("\\.vtp$"), "");
  edges += "_edges.vtp";
  try {
    writePolyDataVTP(path.toStdString(), impl_->last.litMesh);
    writePolyDataVTP(edges.toStdString(), impl_->last.edges);
  } catch (const std::exception& e) {
    impl_->statusLabel->setText(QString("Export: ") + e.what());
    return false;
  }
  impl_->statusLabel->setText("Wrote " + path + " and " + edges);
  return true;
}

bool MainWindow::saveViewScreenshot(const QString& path) {
  return impl_->view->saveScreenshot(path.toStdString());
}

bool MainWindow::saveWindowScreenshot(const QString& path) {
  impl_->view->render();
  return grab().save(path, "PNG");
}

void MainWindow::resetCamera() {
  impl_->view->resetCamera();
  impl_->view->render();
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (impl_->computing) {
    impl_->pipeline.requestAbort();
    impl_->watcher.waitForFinished();
  }
  event->accept();
}

void MainWindow::keyPressEvent(QKeyEvent* event) {
  switch (event->key()) {
    case Qt::Key_Right: stepForward(); break;
    case Qt::Key_Left: stepBack(); break;
    case Qt::Key_Space: setPlaying(!impl_->playAction->isChecked()); break;
    case Qt::Key_Escape: cancelComputation(); break;
    default: QMainWindow::keyPressEvent(event); return;
  }
  event->accept();
}

}  // namespace penumbra::gui
