#include "SceneView.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellPicker.h>
#include <vtkCleanPolyData.h>
#include <vtkContourFilter.h>
#include <vtkContourTriangulator.h>
#include <vtkCubeSource.h>
#include <vtkDataSetMapper.h>
#include <vtkDoubleArray.h>
#include <vtkExtractSelection.h>
#include <vtkGlyph3DMapper.h>
#include <vtkLabeledDataMapper.h>
#include <vtkActor2D.h>
#include <vtkIdList.h>
#include <vtkIdTypeArray.h>
#include <vtkImageData.h>
#include <vtkIntArray.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkSelection.h>
#include <vtkSelectionNode.h>
#include <vtkSphereSource.h>
#include <vtkStripper.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkThreshold.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "PenumbraFalseColour.h"

namespace penumbra::gui {

namespace {

using Colour = std::array<double, 3>;
const Colour kBackground{0.16, 0.17, 0.20};
const Colour kLight{1.00, 0.86, 0.10};


const std::array<Colour, 3> kClasses{{{0.10, 0.12, 0.45}, {0.95, 0.55, 0.15}, {1.00, 0.97, 0.75}}};

const char* const kLayerNames[] = {"edges",          "surfaces",       "voxels", "motion-volume",
                                   "modified-regions", "classification", "isolux", "grid"};

/// A lookup table with the given RGB per integer value 0..n-1.
vtkSmartPointer<vtkLookupTable> categoricalTable(const std::vector<Colour>& colours) {
  auto table = vtkSmartPointer<vtkLookupTable>::New();
  table->SetNumberOfTableValues(static_cast<vtkIdType>(colours.size()));
  for (std::size_t i = 0; i < colours.size(); ++i)
    table->SetTableValue(static_cast<vtkIdType>(i), colours[i][0], colours[i][1], colours[i][2], 1.0);
  table->SetTableRange(0.0, static_cast<double>(colours.size() - 1));
  table->SetNanColor(0.5, 0.5, 0.5, 1.0);
  table->Build();
  return table;
}

vtkSmartPointer<vtkLookupTable> eventTable() {
  std::vector<Colour> colours;
  for (const EventStyle& e : eventStyles()) colours.push_back(e.colour);
  return categoricalTable(colours);
}

/// The value ramp: Turbo (the project's false colour) or grey.
vtkSmartPointer<vtkLookupTable> valueTable(double low, double high, bool grey) {
  auto table = vtkSmartPointer<vtkLookupTable>::New();
  table->SetNumberOfTableValues(256);
  for (int i = 0; i < 256; ++i) {
    const double t = i / 255.0;
    if (grey) {
      table->SetTableValue(i, t, t, t, 1.0);
    } else {
      const std::array<double, 3> c = falseColourRamp(t);
      table->SetTableValue(i, c[0], c[1], c[2], 1.0);
    }
  }
  table->SetTableRange(low, high > low ? high : low + 1.0);
  table->SetNanColor(0.6, 0.6, 0.6, 1.0);
  table->Build();
  return table;
}

/// A round step giving about `count` levels below `maximum`.
double roundStep(double maximum, int count) {
  if (!(maximum > 0.0) || count < 1) return 0.0;
  const double raw = maximum / (count + 1);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (m * magnitude >= raw) return m * magnitude;
  return 10.0 * magnitude;
}

void unlit(vtkActor* actor) {
  actor->GetProperty()->SetAmbient(1.0);
  actor->GetProperty()->SetDiffuse(0.0);
  actor->GetProperty()->SetSpecular(0.0);
}

std::string format(const char* pattern, double value) {
  char text[64];
  std::snprintf(text, sizeof text, pattern, value);
  return text;
}

/// The cells of the lit mesh on polygons whose front faces up (floors,
/// desks: the work planes isolux lines are drawn on), from the scene
/// polygons' normals.
vtkSmartPointer<vtkPolyData> upFacing(const FrameResult& result) {
  std::vector<bool> up;
  vtkDataArray* normals = result.polygons->GetCellData()->GetNormals();
  if (normals == nullptr) normals = result.polygons->GetCellData()->GetArray("Normals");
  vtkDataArray* polygonIds = result.polygons->GetCellData()->GetArray("PolygonId");
  if (normals != nullptr && polygonIds != nullptr)
    for (vtkIdType c = 0; c < result.polygons->GetNumberOfCells(); ++c) {
      const auto id = static_cast<std::size_t>(polygonIds->GetTuple1(c));
      if (id >= up.size()) up.resize(id + 1, false);
      up[id] = normals->GetComponent(c, 2) > 0.7;
    }
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(result.litMesh->GetPoints());
  out->GetPointData()->ShallowCopy(result.litMesh->GetPointData());
  vtkNew<vtkCellArray> polys;
  vtkDataArray* meshIds = result.litMesh->GetCellData()->GetArray("PolygonId");
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; meshIds != nullptr && c < result.litMesh->GetNumberOfCells(); ++c) {
    const auto id = static_cast<std::size_t>(meshIds->GetTuple1(c));
    if (id >= up.size() || !up[id]) continue;
    result.litMesh->GetCellPoints(c, ids);
    polys->InsertNextCell(ids);
  }
  out->SetPolys(polys);
  return out;
}

}  // namespace

const char* layerName(Layer layer) { return kLayerNames[static_cast<int>(layer)]; }

Layer layerFromName(const std::string& name) {
  for (int i = 0; i < static_cast<int>(Layer::Count); ++i)
    if (name == kLayerNames[i]) return static_cast<Layer>(i);
  return Layer::Count;
}

const std::array<std::array<double, 3>, 3>& classificationColours() { return kClasses; }

struct SceneView::Impl {
  vtkRenderWindow* window;
  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderer> inset;
  bool haveFrame = false;
  bool grey = false;
  bool luminance = false;
  double low = 0.0, high = 1.0;
  int isoluxCount = 8;
  std::vector<double> levels;
  std::array<bool, static_cast<int>(Layer::Count)> visible{};
  SurfaceFilter surfaceFilter;
  FrameResult frame;
  vtkSmartPointer<vtkPolyData> fans;
  vtkSmartPointer<vtkPolyData> workPlanes;  ///< the lit mesh on up-facing polygons

  // Base.
  vtkNew<vtkPolyDataMapper> surfaceMapper;
  vtkNew<vtkActor> surfaceActor;
  vtkNew<vtkPolyDataMapper> lightMapper;
  vtkNew<vtkActor> lightActor;
  vtkNew<vtkActor> lightOutlineActor;
  vtkNew<vtkScalarBarActor> scalarBar;
  vtkNew<vtkTextActor> caption;
  // Layers.
  vtkNew<vtkPolyDataMapper> edgeMapper;
  vtkNew<vtkActor> edgeActor;
  vtkNew<vtkExtractSelection> surfaceExtract;
  vtkNew<vtkDataSetMapper> surfaceFanMapper;
  vtkNew<vtkActor> surfaceFanActor;
  vtkNew<vtkThreshold> voxelThreshold;
  vtkNew<vtkDataSetMapper> voxelMapper;
  vtkNew<vtkActor> voxelActor;
  vtkNew<vtkScalarBarActor> voxelBar;
  vtkNew<vtkActor> selectedVoxelActor;
  int selectedObject = -1;  ///< the object being moved, outlined; -1 none
  vtkNew<vtkThreshold> objectThreshold;
  vtkNew<vtkDataSetMapper> objectMapper;
  vtkNew<vtkActor> objectActor;
  vtkNew<vtkPolyDataMapper> volumeMapper;
  vtkNew<vtkActor> volumeActor;
  vtkNew<vtkPolyDataMapper> regionMapper;
  vtkNew<vtkActor> regionActor;
  vtkNew<vtkPolyDataMapper> classMapper;
  vtkNew<vtkActor> classActor;
  vtkNew<vtkCleanPolyData> isoluxClean;
  vtkNew<vtkContourFilter> isoluxContour;
  vtkNew<vtkStripper> isoluxStripper;
  vtkNew<vtkPolyDataMapper> isoluxMapper;
  vtkNew<vtkPolyData> labelPoints;
  vtkNew<vtkLabeledDataMapper> labelMapper;
  vtkNew<vtkActor2D> labelActor;
  vtkNew<vtkActor> isoluxActor;
  vtkNew<vtkGlyph3DMapper> gridMapper;
  vtkNew<vtkActor> gridActor;
  // Pick.
  vtkNew<vtkActor> pickMarker;
  vtkNew<vtkTextActor> insetText;
  std::vector<vtkSmartPointer<vtkActor>> insetActors;
  vtkNew<vtkCellPicker> picker;

  explicit Impl(vtkRenderWindow* w) : window(w) {
    renderer->SetBackground(kBackground.data());
    inset->SetBackground(0.08, 0.08, 0.10);
    inset->SetViewport(0.72, 0.02, 0.99, 0.36);
    inset->InteractiveOff();
    inset->DrawOff();
    window->AddRenderer(renderer);
    window->AddRenderer(inset);

    surfaceMapper->SetScalarModeToUsePointFieldData();
    surfaceMapper->InterpolateScalarsBeforeMappingOn();
    surfaceMapper->UseLookupTableScalarRangeOn();
    // Pushed back, so that edges, contours and regions lying on it show.
    surfaceMapper->SetResolveCoincidentTopologyToPolygonOffset();
    surfaceMapper->SetRelativeCoincidentTopologyPolygonOffsetParameters(2.0, 4.0);
    surfaceActor->SetMapper(surfaceMapper);
    unlit(surfaceActor);  // a pixel's colour is the value the scalar bar reads
    // Irradiance lives on the front side: from outside a room its near walls
    // turn their backs to the camera and vanish, so one sees in.
    surfaceActor->GetProperty()->BackfaceCullingOn();
    classMapper->SetResolveCoincidentTopologyToPolygonOffset();
    classMapper->SetRelativeCoincidentTopologyPolygonOffsetParameters(2.0, 4.0);
    classMapper->SetScalarModeToUseCellFieldData();
    classMapper->SelectColorArray("Classification");
    classMapper->SetLookupTable(categoricalTable({kClasses[0], kClasses[1], kClasses[2]}));
    classMapper->UseLookupTableScalarRangeOn();
    classMapper->SetColorModeToMapScalars();
    classActor->SetMapper(classMapper);
    unlit(classActor);
    classActor->GetProperty()->BackfaceCullingOn();

    lightActor->SetMapper(lightMapper);
    lightMapper->ScalarVisibilityOff();
    lightActor->GetProperty()->SetColor(kLight[0], kLight[1], kLight[2]);
    lightActor->GetProperty()->SetOpacity(0.45);  // the occluders below it stay visible
    unlit(lightActor);
    lightOutlineActor->SetMapper(lightMapper);
    lightOutlineActor->GetProperty()->SetRepresentationToWireframe();
    lightOutlineActor->GetProperty()->SetColor(1.0, 1.0, 1.0);
    lightOutlineActor->GetProperty()->SetLineWidth(2.0f);
    unlit(lightOutlineActor);

    scalarBar->SetNumberOfLabels(5);
    scalarBar->SetLabelFormat("%.3g");
    scalarBar->SetOrientationToVertical();
    scalarBar->SetPosition(0.015, 0.25);
    scalarBar->SetPosition2(0.12, 0.55);
    scalarBar->SetBarRatio(0.25);
    scalarBar->UnconstrainedFontSizeOn();
    for (vtkTextProperty* t : {scalarBar->GetTitleTextProperty(), scalarBar->GetLabelTextProperty()}) {
      t->SetFontSize(13);
      t->SetColor(0.95, 0.95, 0.95);
      t->ShadowOff();
      t->ItalicOff();
    }
    scalarBar->GetTitleTextProperty()->BoldOn();
    caption->GetTextProperty()->SetFontSize(14);
    caption->GetTextProperty()->SetColor(0.95, 0.95, 0.95);
    caption->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    caption->GetPositionCoordinate()->SetValue(0.015, 0.94);

    edgeMapper->SetScalarModeToUseCellFieldData();
    edgeMapper->SelectColorArray("EventType");
    edgeMapper->SetLookupTable(eventTable());
    edgeMapper->UseLookupTableScalarRangeOn();
    edgeMapper->SetColorModeToMapScalars();
    edgeActor->SetMapper(edgeMapper);
    edgeActor->GetProperty()->SetLineWidth(2.0f);
    unlit(edgeActor);

    surfaceFanMapper->SetInputConnection(surfaceExtract->GetOutputPort());
    surfaceFanMapper->SetScalarModeToUseCellFieldData();
    surfaceFanMapper->SelectColorArray("EventType");
    surfaceFanMapper->SetLookupTable(eventTable());
    surfaceFanMapper->UseLookupTableScalarRangeOn();
    surfaceFanMapper->SetColorModeToMapScalars();
    surfaceFanActor->SetMapper(surfaceFanMapper);
    surfaceFanActor->GetProperty()->SetOpacity(0.35);
    surfaceFanActor->GetProperty()->SetLineWidth(2.5f);
    unlit(surfaceFanActor);

    // (vtkIdFilter would replace the active SurfaceCount scalars: the ids
    // are added in show().)
    voxelThreshold->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, "SurfaceCount");
    voxelThreshold->SetLowerThreshold(0.5);
    voxelThreshold->SetUpperThreshold(1e30);
    voxelThreshold->SetThresholdFunction(vtkThreshold::THRESHOLD_BETWEEN);
    voxelMapper->SetInputConnection(voxelThreshold->GetOutputPort());
    voxelMapper->SetScalarModeToUseCellFieldData();
    voxelMapper->SelectColorArray("SurfaceCount");
    voxelMapper->SetColorModeToMapScalars();
    voxelMapper->UseLookupTableScalarRangeOn();
    voxelActor->SetMapper(voxelMapper);
    voxelActor->GetProperty()->SetOpacity(0.18);
    voxelActor->GetProperty()->EdgeVisibilityOn();
    voxelActor->GetProperty()->SetEdgeColor(0.75, 0.8, 0.9);
    unlit(voxelActor);
    voxelBar->SetTitle("surfaces / voxel");
    voxelBar->SetNumberOfLabels(4);
    voxelBar->SetLabelFormat("%.0f");
    voxelBar->SetOrientationToHorizontal();
    voxelBar->SetPosition(0.25, 0.01);
    voxelBar->SetPosition2(0.4, 0.09);
    voxelBar->UnconstrainedFontSizeOn();
    voxelBar->GetTitleTextProperty()->SetFontSize(12);
    voxelBar->GetLabelTextProperty()->SetFontSize(11);
    selectedVoxelActor->GetProperty()->SetRepresentationToWireframe();
    selectedVoxelActor->GetProperty()->SetColor(1.0, 1.0, 1.0);
    selectedVoxelActor->GetProperty()->SetLineWidth(3.0f);
    unlit(selectedVoxelActor);

    objectThreshold->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, "ObjectId");
    objectThreshold->SetThresholdFunction(vtkThreshold::THRESHOLD_BETWEEN);
    objectMapper->SetInputConnection(objectThreshold->GetOutputPort());
    objectMapper->ScalarVisibilityOff();
    objectActor->SetMapper(objectMapper);
    objectActor->GetProperty()->SetRepresentationToWireframe();
    objectActor->GetProperty()->SetColor(0.2, 1.0, 0.4);
    objectActor->GetProperty()->SetLineWidth(3.0f);
    unlit(objectActor);

    volumeMapper->SetScalarModeToUseCellFieldData();
    volumeMapper->SelectColorArray("Part");
    volumeMapper->SetLookupTable(categoricalTable({{1.0, 0.55, 0.1}, {0.3, 0.6, 1.0}, {1.0, 0.3, 0.3}}));
    volumeMapper->UseLookupTableScalarRangeOn();
    volumeMapper->SetColorModeToMapScalars();
    volumeActor->SetMapper(volumeMapper);
    volumeActor->GetProperty()->SetOpacity(0.2);
    volumeActor->GetProperty()->EdgeVisibilityOff();
    volumeActor->GetProperty()->SetEdgeColor(1.0, 0.7, 0.3);

    regionMapper->ScalarVisibilityOff();
    regionActor->SetMapper(regionMapper);
    regionActor->GetProperty()->SetColor(0.95, 0.2, 0.85);
    regionActor->GetProperty()->SetOpacity(0.45);
    regionActor->GetProperty()->EdgeVisibilityOn();
    regionActor->GetProperty()->SetEdgeColor(1.0, 0.5, 1.0);
    regionActor->GetProperty()->SetLineWidth(2.0f);
    unlit(regionActor);

    isoluxContour->SetInputConnection(isoluxClean->GetOutputPort());
    isoluxStripper->SetInputConnection(isoluxContour->GetOutputPort());
    isoluxStripper->JoinContiguousSegmentsOn();
    isoluxMapper->SetInputConnection(isoluxStripper->GetOutputPort());
    isoluxMapper->ScalarVisibilityOff();
    isoluxActor->SetMapper(isoluxMapper);
    // (vtkLabeledContourMapper needs a stencil buffer, which the Qt widget's
    // default format lacks: labels are drawn by a vtkLabeledDataMapper at
    // each line's middle instead.)
    labelMapper->SetInputData(labelPoints);
    labelMapper->SetLabelModeToLabelFieldData();
    labelMapper->SetFieldDataName("Level");
    labelMapper->SetLabelFormat("%.4g");
    vtkTextProperty* labelText = labelMapper->GetLabelTextProperty();
    labelText->SetFontSize(13);
    labelText->SetColor(1.0, 1.0, 1.0);
    labelText->BoldOn();
    labelText->ShadowOn();
    labelText->SetJustificationToCentered();
    labelText->SetVerticalJustificationToCentered();
    labelActor->SetMapper(labelMapper);
    isoluxActor->GetProperty()->SetColor(1.0, 1.0, 1.0);
    isoluxActor->GetProperty()->SetLineWidth(1.5f);
    unlit(isoluxActor);

    vtkNew<vtkSphereSource> sphere;
    sphere->SetThetaResolution(12);
    sphere->SetPhiResolution(8);
    gridMapper->SetSourceConnection(sphere->GetOutputPort());
    gridMapper->SetScalarModeToUsePointFieldData();
    gridMapper->SelectColorArray("Value");
    gridMapper->SetColorModeToMapScalars();
    gridMapper->UseLookupTableScalarRangeOn();
    gridMapper->ScalingOff();
    gridActor->SetMapper(gridMapper);

    pickMarker->GetProperty()->SetColor(1.0, 0.15, 0.15);
    insetText->GetTextProperty()->SetFontSize(12);
    insetText->GetTextProperty()->SetColor(0.95, 0.95, 0.95);
    insetText->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    insetText->GetPositionCoordinate()->SetValue(0.03, 0.97);
    insetText->GetTextProperty()->SetVerticalJustificationToTop();

    for (vtkActor* a : layerActors()) renderer->AddActor(a);
    renderer->AddActor(surfaceActor);
    renderer->AddActor(lightActor);
    renderer->AddActor(lightOutlineActor);
    renderer->AddActor(selectedVoxelActor);
    renderer->AddActor(objectActor);
    renderer->AddActor(pickMarker);
    renderer->AddActor2D(scalarBar);
    renderer->AddActor2D(voxelBar);
    renderer->AddActor2D(caption);
    renderer->AddActor2D(labelActor);
    picker->SetTolerance(0.0005);
    updateVisibility();
  }

  std::vector<vtkActor*> layerActors() {
    return {edgeActor, surfaceFanActor, voxelActor, volumeActor, regionActor, classActor, isoluxActor, gridActor};
  }

  bool on(Layer layer) const { return visible[static_cast<int>(layer)]; }

  void updateVisibility() {
    const std::vector<vtkActor*> actors = layerActors();
    for (int i = 0; i < static_cast<int>(Layer::Count); ++i) actors[static_cast<std::size_t>(i)]->SetVisibility(haveFrame && visible[static_cast<std::size_t>(i)]);
    surfaceActor->SetVisibility(haveFrame && !on(Layer::Classification));
    lightActor->SetVisibility(haveFrame);
    lightOutlineActor->SetVisibility(haveFrame);
    scalarBar->SetVisibility(haveFrame && !on(Layer::Classification));
    voxelBar->SetVisibility(haveFrame && on(Layer::Voxels));
    selectedVoxelActor->SetVisibility(haveFrame && selectedVoxelActor->GetMapper() != nullptr);
    objectActor->SetVisibility(haveFrame && selectedObject >= 0);
    caption->SetVisibility(haveFrame);
    labelActor->SetVisibility(haveFrame && on(Layer::Isolux));
  }

  void updateColours() {
    const char* array = luminance ? "Illuminance" : "Irradiance";
    auto table = valueTable(low, high, grey);
    surfaceMapper->SelectColorArray(array);
    surfaceMapper->SetLookupTable(table);
    surfaceMapper->SetColorModeToMapScalars();
    surfaceMapper->ScalarVisibilityOn();
    gridMapper->SetLookupTable(table);
    scalarBar->SetLookupTable(table);
    scalarBar->SetTitle(luminance ? "E (lux)" : "E (W/m\u00b2)");
    isoluxClean->SetInputData(workPlanes);
    isoluxContour->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, array);
  }

  void updateLevels() {
    levels.clear();
    // Over the work planes' values up to their 95th percentile, so that a
    // small hot spot (an object's top just under the light) does not take
    // every level.
    double top = high;
    if (workPlanes != nullptr)
      if (vtkDataArray* values = workPlanes->GetPointData()->GetArray(luminance ? "Illuminance" : "Irradiance")) {
        std::vector<double> used;
        vtkNew<vtkIdList> ids;
        for (vtkIdType c = 0; c < workPlanes->GetNumberOfCells(); c += 1 + workPlanes->GetNumberOfCells() / 20000) {
          workPlanes->GetCellPoints(c, ids);
          for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k) used.push_back(values->GetTuple1(ids->GetId(k)));
        }
        if (!used.empty()) {
          auto at = used.begin() + static_cast<std::ptrdiff_t>(0.95 * static_cast<double>(used.size() - 1));
          std::nth_element(used.begin(), at, used.end());
          if (*at > 0.0) top = *at;
        }
      }
    const double step = roundStep(top, isoluxCount);
    if (step > 0.0)
      for (double v = step; v < high && levels.size() < 50; v += step) levels.push_back(v);
    isoluxContour->SetNumberOfContours(static_cast<int>(levels.size()));
    for (std::size_t i = 0; i < levels.size(); ++i) isoluxContour->SetValue(static_cast<int>(i), levels[i]);
    isoluxContour->Modified();
    updateLabels();
  }

  /// One label at the middle of each isolux line long enough to carry one.
  void updateLabels() {
    vtkNew<vtkPoints> points;
    vtkNew<vtkDoubleArray> values;
    values->SetName("Level");
    if (haveFrame && !levels.empty()) {
      isoluxStripper->Update();
      vtkPolyData* lines = isoluxStripper->GetOutput();
      vtkDataArray* scalars = lines->GetPointData()->GetScalars();
      const double* b = frame.litMesh->GetBounds();
      const double diagonal = std::hypot(b[1] - b[0], b[3] - b[2], b[5] - b[4]);
      const double minimum = 0.12 * diagonal, apart = 0.06 * diagonal;
      vtkNew<vtkIdList> ids;
      lines->GetLines()->InitTraversal();
      while (lines->GetLines()->GetNextCell(ids)) {
        double length = 0.0;
        for (vtkIdType k = 1; k < ids->GetNumberOfIds(); ++k) {
          double p[3], q[3];
          lines->GetPoint(ids->GetId(k - 1), p);
          lines->GetPoint(ids->GetId(k), q);
          length += std::hypot(q[0] - p[0], q[1] - p[1], q[2] - p[2]);
        }
        if (length < minimum || ids->GetNumberOfIds() < 2) continue;
        const vtkIdType middle = ids->GetId(ids->GetNumberOfIds() / 2);
        double at[3];
        lines->GetPoint(middle, at);
        bool crowded = false;  // labels too close to one already placed are left out
        for (vtkIdType k = 0; k < points->GetNumberOfPoints() && !crowded; ++k) {
          double q[3];
          points->GetPoint(k, q);
          crowded = std::hypot(q[0] - at[0], q[1] - at[1], q[2] - at[2]) < apart;
        }
        if (crowded) continue;
        points->InsertNextPoint(at);
        values->InsertNextValue(scalars != nullptr ? scalars->GetTuple1(middle) : 0.0);
      }
    }
    labelPoints->SetPoints(points);
    labelPoints->GetPointData()->Initialize();
    labelPoints->GetPointData()->AddArray(values);
    labelPoints->Modified();
  }

  void updateSurfaceFilter() {
    if (fans == nullptr) return;
    surfaceExtract->SetInputData(0, fans);
    if (surfaceFilter.mode == SurfaceFilter::All) {
      surfaceExtract->SetInputData(1, nullptr);
      // No selection: vtkExtractSelection would extract nothing, so show the
      // fans directly.
      surfaceFanMapper->SetInputData(fans);
      return;
    }
    vtkNew<vtkSelectionNode> node;
    node->SetFieldType(vtkSelectionNode::CELL);
    node->SetContentType(vtkSelectionNode::VALUES);
    // The selection list must have the type of the array it selects on.
    const char* name = surfaceFilter.mode == SurfaceFilter::OneLight ? "LightId" : "SurfaceId";
    vtkDataArray* field = fans->GetCellData()->GetArray(name);
    if (field == nullptr) return;
    vtkSmartPointer<vtkDataArray> values = vtkSmartPointer<vtkDataArray>::Take(field->NewInstance());
    values->SetName(name);
    if (surfaceFilter.mode == SurfaceFilter::OneLight) {
      values->InsertNextTuple1(surfaceFilter.lightId);
    } else {
      for (int id : surfaceFilter.surfaceIds) values->InsertNextTuple1(id);
      if (surfaceFilter.surfaceIds.empty()) values->InsertNextTuple1(-2);  // none
    }
    node->SetSelectionList(values);
    vtkNew<vtkSelection> selection;
    selection->AddNode(node);
    surfaceExtract->SetInputData(1, selection);
    surfaceFanMapper->SetInputConnection(surfaceExtract->GetOutputPort());
  }
};

SceneView::SceneView(vtkRenderWindow* window) : impl_(std::make_unique<Impl>(window)) {}
SceneView::~SceneView() = default;

bool SceneView::hasFrame() const { return impl_->haveFrame; }

void SceneView::show(const FrameResult& result, vtkPolyData* fans, bool frameCamera) {
  Impl& v = *impl_;
  v.frame = result;
  v.fans = fans;
  v.luminance = result.luminance;
  v.haveFrame = result.ok && result.litMesh != nullptr;
  if (!v.haveFrame) {
    v.updateVisibility();
    return;
  }
  double range[2] = {0.0, 1.0};
  if (vtkDataArray* values = result.litMesh->GetPointData()->GetArray(v.luminance ? "Illuminance" : "Irradiance"))
    values->GetRange(range);
  v.low = std::min(0.0, range[0]);
  v.high = range[1] > v.low ? range[1] : v.low + 1.0;
  v.surfaceMapper->SetInputData(result.litMesh);
  v.classMapper->SetInputData(result.litMesh);
  v.lightMapper->SetInputData(result.lights);
  v.edgeMapper->SetInputData(result.edges);
  v.volumeMapper->SetInputData(result.motionVolumes);
  v.regionMapper->SetInputData(result.modifiedRegions);
  {
    auto grid = vtkSmartPointer<vtkImageData>::New();
    grid->ShallowCopy(result.grid);
    vtkNew<vtkIdTypeArray> ids;
    ids->SetName("VoxelId");
    ids->SetNumberOfTuples(grid->GetNumberOfCells());
    for (vtkIdType c = 0; c < grid->GetNumberOfCells(); ++c) ids->SetValue(c, c);
    grid->GetCellData()->AddArray(ids);
    grid->GetCellData()->SetActiveScalars("SurfaceCount");
    v.voxelThreshold->SetInputData(grid);
  }
  {
    double countRange[2] = {0.0, 1.0};
    if (vtkDataArray* counts = result.grid->GetCellData()->GetArray("SurfaceCount")) counts->GetRange(countRange);
    vtkNew<vtkLookupTable> table;
    table->SetHueRange(0.62, 0.0);
    table->SetTableRange(1.0, std::max(2.0, countRange[1]));
    table->Build();
    v.voxelMapper->SetLookupTable(table);
    v.voxelBar->SetLookupTable(table);
  }
  v.objectThreshold->SetInputData(result.polygons);
  v.workPlanes = upFacing(result);
  v.updateColours();
  v.updateLevels();
  v.updateSurfaceFilter();
  {
    std::ostringstream text;
    const std::string name = result.fileName.substr(result.fileName.find_last_of('/') + 1);
    text << name << "  |  frame " << result.frame << " of " << result.frameCount;
    if (!result.offsets.empty()) {
      text << "  |  moved:";
      for (const auto& [object, offset] : result.offsets)
        for (const auto& [index, objectName] : result.dynamicObjects)
          if (index == object) text << " " << objectName;
    }
    v.caption->SetInput(text.str().c_str());
  }
  v.updateVisibility();
  if (frameCamera) resetCamera();
}

void SceneView::setSelectedObject(int objectId) {
  Impl& v = *impl_;
  v.selectedObject = objectId;
  v.objectThreshold->SetLowerThreshold(objectId - 0.5);
  v.objectThreshold->SetUpperThreshold(objectId + 0.5);
  v.updateVisibility();
}

int SceneView::selectedObject() const { return impl_->selectedObject; }

void SceneView::setLayerVisible(Layer layer, bool visible) {
  if (layer == Layer::Count) return;
  impl_->visible[static_cast<std::size_t>(layer)] = visible;
  impl_->updateVisibility();
}

bool SceneView::layerVisible(Layer layer) const {
  return layer != Layer::Count && impl_->visible[static_cast<std::size_t>(layer)];
}

void SceneView::setGrey(bool grey) {
  impl_->grey = grey;
  if (impl_->haveFrame) impl_->updateColours();
}

void SceneView::setSurfaceFilter(const SurfaceFilter& filter) {
  impl_->surfaceFilter = filter;
  impl_->updateSurfaceFilter();
}

void SceneView::setIsoluxLevels(int count) {
  impl_->isoluxCount = std::max(1, count);
  impl_->updateLevels();
}

std::vector<double> SceneView::isoluxLevels() const { return impl_->levels; }

void SceneView::clearPick() {
  Impl& v = *impl_;
  v.pickMarker->SetMapper(nullptr);
  v.pickMarker->VisibilityOff();
  for (auto& a : v.insetActors) v.inset->RemoveActor(a);
  v.insetActors.clear();
  v.inset->RemoveActor2D(v.insetText);
  v.inset->DrawOff();
}

void SceneView::showPick(const PickResult& pick) {
  clearPick();
  Impl& v = *impl_;
  if (!pick.ok || !v.haveFrame) return;
  const double* b = v.frame.litMesh->GetBounds();
  const double size = std::hypot(b[1] - b[0], b[3] - b[2], b[5] - b[4]);
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(pick.point.data());
  sphere->SetRadius(0.008 * size);
  sphere->SetThetaResolution(16);
  sphere->SetPhiResolution(12);
  vtkNew<vtkPolyDataMapper> marker;
  marker->SetInputConnection(sphere->GetOutputPort());
  v.pickMarker->SetMapper(marker);
  v.pickMarker->VisibilityOn();

  // The inset: each light seen from the picked point's side, its visible
  // part filled bright, the rest dark.
  if (pick.lights.empty()) return;
  const LightAspect& aspect = pick.lights.front();
  auto polygonData = [](const std::vector<std::vector<Point3>>& loops, bool closeAsLines) {
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> cells;
    for (const auto& loop : loops) {
      if (loop.size() < 2) continue;
      const vtkIdType first = points->GetNumberOfPoints();
      for (const Point3& p : loop) points->InsertNextPoint(p.data());
      cells->InsertNextCell(static_cast<vtkIdType>(loop.size() + 1));
      for (std::size_t k = 0; k < loop.size(); ++k) cells->InsertCellPoint(first + static_cast<vtkIdType>(k));
      cells->InsertCellPoint(first);
    }
    auto data = vtkSmartPointer<vtkPolyData>::New();
    data->SetPoints(points);
    if (closeAsLines) data->SetLines(cells);
    else data->SetPolys(cells);
    return data;
  };
  auto addActor = [&](vtkPolyData* data, const Colour& colour, double lineWidth) {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(data);
    mapper->ScalarVisibilityOff();
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
    actor->GetProperty()->SetLineWidth(static_cast<float>(lineWidth));
    unlit(actor);
    v.inset->AddActor(actor);
    v.insetActors.push_back(actor);
  };
  addActor(polygonData({aspect.light}, false), {0.22, 0.22, 0.26}, 1.0);
  if (!aspect.visibleLoops.empty()) {
    // Loops with holes: triangulated as contours (vtkContourTriangulator
    // takes the outer loops and holes from their nesting).
    vtkNew<vtkContourTriangulator> fill;
    fill->SetInputData(polygonData(aspect.visibleLoops, true));
    fill->Update();
    auto filled = vtkSmartPointer<vtkPolyData>::New();
    filled->DeepCopy(fill->GetOutput());
    addActor(filled, kLight, 1.0);
    addActor(polygonData(aspect.visibleLoops, true), {1.0, 1.0, 1.0}, 2.0);
  }
  addActor(polygonData({aspect.light}, true), {0.7, 0.7, 0.75}, 1.5);
  {
    std::ostringstream text;
    text << "backprojection, light " << aspect.lightId << "\n"
         << format("%.4g", aspect.irradiance) << (v.luminance ? " lux" : " W/m\u00b2") << "  ("
         << aspect.visibleLoops.size() << (aspect.visibleLoops.size() == 1 ? " loop)" : " loops)");
    v.insetText->SetInput(text.str().c_str());
    v.inset->AddActor2D(v.insetText);
  }
  // Look at the light from the point's side, along its normal.
  Point3 centre{0, 0, 0}, normal{0, 0, 0};
  const auto& light = aspect.light;
  for (std::size_t i = 0; i < light.size(); ++i) {
    const Point3& p = light[i];
    const Point3& q = light[(i + 1) % light.size()];
    normal[0] += (p[1] - q[1]) * (p[2] + q[2]);
    normal[1] += (p[2] - q[2]) * (p[0] + q[0]);
    normal[2] += (p[0] - q[0]) * (p[1] + q[1]);
    for (int k = 0; k < 3; ++k) centre[static_cast<std::size_t>(k)] += p[static_cast<std::size_t>(k)] / static_cast<double>(light.size());
  }
  const double length = std::hypot(normal[0], normal[1], normal[2]);
  if (length > 0.0)
    for (double& c : normal) c /= length;
  vtkCamera* camera = v.inset->GetActiveCamera();
  camera->SetFocalPoint(centre.data());
  camera->SetPosition(centre[0] + normal[0], centre[1] + normal[1], centre[2] + normal[2]);
  camera->SetViewUp(std::abs(normal[1]) < 0.9 ? 0.0 : 1.0, std::abs(normal[1]) < 0.9 ? 1.0 : 0.0, 0.0);
  camera->ParallelProjectionOn();
  v.inset->ResetCamera();
  camera->SetParallelScale(camera->GetParallelScale() * 0.9);
  v.inset->DrawOn();
}

void SceneView::setSelectedVoxel(int voxel) {
  Impl& v = *impl_;
  if (voxel < 0 || v.frame.grid == nullptr || voxel >= v.frame.grid->GetNumberOfCells()) {
    v.selectedVoxelActor->SetMapper(nullptr);
    v.updateVisibility();
    return;
  }
  double bounds[6];
  v.frame.grid->GetCellBounds(voxel, bounds);
  vtkNew<vtkCubeSource> cube;
  cube->SetBounds(bounds);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(cube->GetOutputPort());
  v.selectedVoxelActor->SetMapper(mapper);
  v.updateVisibility();
}

void SceneView::showCalculationGrid(const CalculationGrid& grid) {
  Impl& v = *impl_;
  vtkNew<vtkPoints> points;
  vtkNew<vtkDoubleArray> values;
  values->SetName("Value");
  for (const CalculationGrid::Point& p : grid.points) {
    points->InsertNextPoint(p.position.data());
    values->InsertNextValue(p.value);
  }
  vtkNew<vtkPolyData> data;
  data->SetPoints(points);
  data->GetPointData()->AddArray(values);
  v.gridMapper->SetInputData(data);
  v.gridMapper->SetScaleFactor(1.0);
  const double radius = 0.18 * std::min(grid.cellWidth, grid.cellHeight);
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(radius > 0.0 ? radius : 0.01);
  sphere->SetThetaResolution(12);
  sphere->SetPhiResolution(8);
  v.gridMapper->SetSourceConnection(sphere->GetOutputPort());
  v.updateColours();
}

void SceneView::resetCamera() {
  Impl& v = *impl_;
  if (!v.haveFrame) return;
  double bounds[6];
  v.frame.litMesh->GetBounds(bounds);
  const double centre[3] = {(bounds[0] + bounds[1]) / 2, (bounds[2] + bounds[3]) / 2, (bounds[4] + bounds[5]) / 2};
  const double azimuth = 225.0 * M_PI / 180.0, elevation = 55.0 * M_PI / 180.0;
  const double direction[3] = {std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth),
                               std::sin(elevation)};
  vtkCamera* camera = v.renderer->GetActiveCamera();
  camera->SetFocalPoint(centre);
  camera->SetPosition(centre[0] + direction[0], centre[1] + direction[1], centre[2] + direction[2]);
  camera->SetViewUp(0.0, 0.0, 1.0);
  camera->SetViewAngle(30.0);
  v.renderer->ResetCamera(bounds);
  camera->Zoom(1.35);
  v.renderer->ResetCameraClippingRange();
}

ViewHit SceneView::pick(int x, int y) {
  Impl& v = *impl_;
  ViewHit hit;
  if (!v.haveFrame) return hit;
  v.picker->InitializePickList();
  v.picker->PickFromListOn();
  const bool voxels = v.on(Layer::Voxels);
  v.picker->AddPickList(voxels ? static_cast<vtkActor*>(v.voxelActor) :
                        v.on(Layer::Classification) ? static_cast<vtkActor*>(v.classActor)
                                                    : static_cast<vtkActor*>(v.surfaceActor));
  if (v.picker->Pick(x, y, 0.0, v.renderer) == 0 || v.picker->GetCellId() < 0) return hit;
  double position[3];
  v.picker->GetPickPosition(position);
  hit.position = {position[0], position[1], position[2]};
  vtkDataSet* data = v.picker->GetDataSet();
  if (voxels) {
    vtkDataArray* ids = data != nullptr ? data->GetCellData()->GetArray("VoxelId") : nullptr;
    if (ids == nullptr) return hit;
    hit.kind = ViewHit::Voxel;
    hit.voxel = static_cast<int>(ids->GetTuple1(v.picker->GetCellId()));
    return hit;
  }
  vtkDataArray* polygonIds = data != nullptr ? data->GetCellData()->GetArray("PolygonId") : nullptr;
  if (polygonIds == nullptr) return hit;
  hit.kind = ViewHit::Surface;
  hit.polygonId = static_cast<int>(polygonIds->GetTuple1(v.picker->GetCellId()));
  return hit;
}

void SceneView::render() { impl_->window->Render(); }

bool SceneView::saveScreenshot(const std::string& path) {
  impl_->window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(impl_->window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(grab->GetOutputPort());
  writer->SetFileName(path.c_str());
  writer->Write();
  return writer->GetErrorCode() == 0;
}

}  // namespace penumbra::gui
