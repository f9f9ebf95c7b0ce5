#include "events/EventStyle.h"
#include "MeshPicture.h"

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkColorTransferFunction.h>
#include <vtkDataArray.h>
#include <vtkIdList.h>
#include <vtkCoordinate.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty2D.h>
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
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <system_error>

#include "CameraFraming.h"
#include "FrameFiles.h"
#include "SurfaceSelection.h"

namespace penumbra::render {
namespace {

namespace fs = std::filesystem;

using Colour = std::array<double, 3>;

const Colour kBackground{0.16, 0.17, 0.20};
const Colour kText{0.95, 0.95, 0.95};
const Colour kPlainSurface{0.40, 0.41, 0.44};  // --show edges: dark, for the bright edges
const Colour kLight{1.00, 0.86, 0.10};
const Colour kNoValue{0.62, 0.62, 0.62};        // a corner without a finite irradiance

const std::array<EventStyle, 7>& kEvents = eventStyles();  // EventType 0..6, shared with the app

// An "inferno"-like ramp, dark to bright: samples of matplotlib's inferno.
const std::array<Colour, 11> kRamp{{{0.001, 0.000, 0.014},
                                    {0.087, 0.045, 0.225},
                                    {0.258, 0.039, 0.406},
                                    {0.416, 0.091, 0.433},
                                    {0.578, 0.148, 0.404},
                                    {0.736, 0.216, 0.330},
                                    {0.865, 0.317, 0.226},
                                    {0.955, 0.469, 0.100},
                                    {0.988, 0.645, 0.040},
                                    {0.964, 0.844, 0.273},
                                    {0.988, 0.998, 0.645}}};

/// The folder of `out` must exist; `out` must not be a folder.
void checkOutputPath(const std::string& out) {
  const fs::path path(out);
  const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(folder, ec))
    throw InputError("--out '" + out + "': folder '" + folder.string() + "' does not exist");
  if (fs::is_directory(path, ec)) throw InputError("--out '" + out + "' is a folder");
  if (path.filename().empty()) throw InputError("--out '" + out + "' names no file");
}

std::string withThousands(std::size_t n) {
  std::string digits = std::to_string(n);
  for (int at = static_cast<int>(digits.size()) - 3; at > 0; at -= 3)
    digits.insert(static_cast<std::size_t>(at), ",");
  return digits;
}

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

struct FieldStatistics {
  IrradianceRange range;       ///< of the finite values; {0, 1} when there are none
  bool anyFinite = false;
  std::size_t nonFinite = 0;  ///< triangle corners without a finite value
};

FieldStatistics irradianceStatistics(vtkPolyData* surface) {
  vtkDataArray* irradiance = surface->GetPointData()->GetArray("Irradiance");
  FieldStatistics statistics;
  double low = std::numeric_limits<double>::infinity();
  double high = -low;
  vtkNew<vtkIdList> ids;
  vtkCellArray* polys = surface->GetPolys();
  for (vtkIdType i = 0; i < polys->GetNumberOfCells(); ++i) {
    polys->GetCellAtId(i, ids);
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k) {
      const double value = irradiance->GetTuple1(ids->GetId(k));
      if (!std::isfinite(value)) {
        ++statistics.nonFinite;
        continue;
      }
      low = std::min(low, value);
      high = std::max(high, value);
    }
  }
  statistics.anyFinite = low <= high;
  statistics.range = statistics.anyFinite ? IrradianceRange{low, high} : IrradianceRange{0.0, 1.0};
  return statistics;
}

/// The colour scale for data spanning `range`: the range itself, widened
/// around a uniform field's value.
IrradianceRange scaleFor(const IrradianceRange& range) {
  if (range.max - range.min > 1e-12 * std::max(1.0, std::abs(range.max))) return range;
  const double pad = std::max(1e-3, 0.05 * std::abs(range.max));
  return {range.min - pad, range.max + pad};
}

vtkSmartPointer<vtkColorTransferFunction> irradianceColours(const IrradianceRange& range) {
  auto colours = vtkSmartPointer<vtkColorTransferFunction>::New();
  colours->SetColorSpaceToRGB();
  for (std::size_t i = 0; i < kRamp.size(); ++i) {
    const double t = static_cast<double>(i) / static_cast<double>(kRamp.size() - 1);
    colours->AddRGBPoint(range.min + t * (range.max - range.min), kRamp[i][0], kRamp[i][1],
                         kRamp[i][2]);
  }
  colours->ClampingOn();
  colours->SetNanColor(kNoValue[0], kNoValue[1], kNoValue[2]);
  return colours;
}

/// Per-cell RGB colours of the event edges, from their EventType.
void colourByEventType(vtkPolyData* events) {
  vtkDataArray* eventType = events->GetCellData()->GetArray("EventType");
  vtkNew<vtkUnsignedCharArray> colours;
  colours->SetName("EventColour");
  colours->SetNumberOfComponents(3);
  colours->SetNumberOfTuples(events->GetNumberOfCells());
  for (vtkIdType i = 0; i < events->GetNumberOfCells(); ++i) {
    const int type = std::clamp(static_cast<int>(eventType->GetTuple1(i)), 0, 6);
    for (int c = 0; c < 3; ++c)
      colours->SetComponent(i, c, std::round(255.0 * kEvents[static_cast<std::size_t>(type)].colour[c]));
  }
  events->GetCellData()->SetScalars(colours);
}

vtkSmartPointer<vtkPolyData> lightOutlines(const std::vector<LightOutline>& lights) {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  for (const LightOutline& light : lights) {
    const vtkIdType first = points->GetNumberOfPoints();
    for (const auto& p : light) points->InsertNextPoint(p.data());
    lines->InsertNextCell(static_cast<vtkIdType>(light.size() + 1));
    for (std::size_t v = 0; v < light.size(); ++v)
      lines->InsertCellPoint(first + static_cast<vtkIdType>(v));
    lines->InsertCellPoint(first);
  }
  auto outlines = vtkSmartPointer<vtkPolyData>::New();
  outlines->SetPoints(points);
  outlines->SetLines(lines);
  return outlines;
}

vtkSmartPointer<vtkActor> lineActor(vtkPolyData* lines, const Colour& colour, double width,
                                    bool cellColours) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(lines);
  if (cellColours) {
    mapper->SetScalarModeToUseCellData();
    mapper->SetColorModeToDirectScalars();
    mapper->ScalarVisibilityOn();
  } else {
    mapper->ScalarVisibilityOff();
  }
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
  actor->GetProperty()->SetLineWidth(static_cast<float>(width));
  actor->GetProperty()->LightingOff();
  return actor;
}

void styleText(vtkTextProperty* text, int fontSize, bool bold = false) {
  text->SetColor(kText[0], kText[1], kText[2]);
  text->SetFontFamilyToArial();
  text->SetFontSize(fontSize);
  text->SetBold(bold);
  text->SetItalic(false);
  text->SetShadow(false);
}

struct LegendEntry {
  std::string label;
  Colour colour;
  bool patch = false;  ///< a filled square (a surface colour), not a line
};

/// A legend in `panel` (a renderer whose viewport is `viewportHeight` pixels
/// high): a bold title, then one row per entry, a short bar (or a square) of
/// its colour and its label; the title's top `topPixels` below the top edge.
/// Counts in the labels are line cells (a curved EEE edge is many).
void addLegend(vtkRenderer* panel, const std::string& title, const std::vector<LegendEntry>& entries,
               int viewportHeight, double topPixels, int titleSize, int labelSize) {
  const double row = 1.55 * labelSize;
  const double left = 0.6 * labelSize;
  double y = viewportHeight - topPixels - titleSize;

  vtkNew<vtkTextActor> heading;
  heading->SetInput(title.c_str());
  styleText(heading->GetTextProperty(), titleSize, true);
  heading->GetPositionCoordinate()->SetCoordinateSystemToViewport();
  heading->GetPositionCoordinate()->SetValue(left, y);
  panel->AddActor2D(heading);
  y -= 0.5 * titleSize;

  const double barLength = 1.8 * labelSize, barThickness = std::max(3.0, 0.32 * labelSize);
  for (const LegendEntry& entry : entries) {
    y -= row;
    vtkNew<vtkPoints> points;
    const double thickness = entry.patch ? 0.9 * labelSize : barThickness;
    const double barY = y + 0.5 * labelSize - 0.5 * thickness;
    points->InsertNextPoint(left, barY, 0);
    points->InsertNextPoint(left + barLength, barY, 0);
    points->InsertNextPoint(left + barLength, barY + thickness, 0);
    points->InsertNextPoint(left, barY + thickness, 0);
    vtkNew<vtkCellArray> polys;
    const vtkIdType quad[4] = {0, 1, 2, 3};
    polys->InsertNextCell(4, quad);
    vtkNew<vtkPolyData> bar;
    bar->SetPoints(points);
    bar->SetPolys(polys);
    vtkNew<vtkCoordinate> viewportCoordinates;
    viewportCoordinates->SetCoordinateSystemToViewport();
    vtkNew<vtkPolyDataMapper2D> barMapper;
    barMapper->SetInputData(bar);
    barMapper->SetTransformCoordinate(viewportCoordinates);
    vtkNew<vtkActor2D> barActor;
    barActor->SetMapper(barMapper);
    barActor->GetProperty()->SetColor(entry.colour[0], entry.colour[1], entry.colour[2]);
    panel->AddActor2D(barActor);

    vtkNew<vtkTextActor> text;
    text->SetInput(entry.label.c_str());
    styleText(text->GetTextProperty(), labelSize);
    text->GetPositionCoordinate()->SetCoordinateSystemToViewport();
    text->GetPositionCoordinate()->SetValue(left + barLength + 0.6 * labelSize, y);
    panel->AddActor2D(text);
  }
}

std::string viewName(View view) {
  switch (view) {
    case View::Top: return "top view";
    case View::Front: return "front view";
    case View::Perspective: break;
  }
  return "perspective view";
}

/// Renders and writes `out` through a temporary file beside it.
void writePicture(vtkRenderWindow* window, const std::string& out) {
  window->Render();
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();

  const fs::path path(out);
  const fs::path temporary =
      path.parent_path() / ("." + path.filename().string() + ".tmp-" + std::to_string(getpid()));
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputConnection(grab->GetOutputPort());
  writer->SetFileName(temporary.string().c_str());
  writer->Write();
  std::error_code ec;
  if (writer->GetErrorCode() != 0 || !fs::exists(temporary, ec)) {
    fs::remove(temporary, ec);
    throw InputError("cannot write '" + out + "'");
  }
  fs::rename(temporary, path, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw InputError("cannot write '" + out + "': " + ec.message());
  }
}

}  // namespace

PictureSummary renderPicture(const RenderOptions& options) {
  if (options.show == Show::Edges && options.edges.empty())
    throw UsageError("--show edges needs --edges EDGES.vtp");
  checkOutputPath(options.out);

  // --- The files.
  const bool showIrradiance = options.show != Show::Edges;
  const bool showEdges = options.show != Show::Irradiance && !options.edges.empty();
  vtkSmartPointer<vtkPolyData> mesh = readMeshFile(options.mesh, showIrradiance);
  vtkSmartPointer<vtkPolyData> edges;
  if (showEdges) edges = readEdgesFile(options.edges);
  std::vector<LightOutline> lights;
  if (!options.scene.empty()) lights = readSceneLights(options.scene);

  PictureSummary summary;
  const std::vector<long long> polygonOf = polygonOfEachTriangle(mesh);
  const std::set<long long> allPolygons(polygonOf.begin(), polygonOf.end());
  summary.triangles = polygonOf.size();
  summary.polygons = allPolygons.size();
  summary.edges = edges != nullptr ? static_cast<std::size_t>(edges->GetNumberOfLines()) : 0;

  // --- The candidates: --polygons, or all.
  std::vector<bool> keep(polygonOf.size(), true);
  if (!options.polygons.empty()) {
    if (mesh->GetCellData()->GetArray("PolygonId") == nullptr)
      throw InputError("mesh file '" + options.mesh + "' has no cell data 'PolygonId' (--polygons)");
    const std::set<long long> wanted(options.polygons.begin(), options.polygons.end());
    for (long long id : wanted)
      if (allPolygons.count(id) == 0)
        throw InputError("--polygons: " + std::to_string(id) + " is not a PolygonId of '" +
                         options.mesh + "'");
    for (std::size_t i = 0; i < keep.size(); ++i) keep[i] = wanted.count(polygonOf[i]) > 0;
  }
  const Bounds meshBounds = usedPointBounds(mesh);
  const Bounds bounds = usedPointBounds(keepTriangles(mesh, keep));

  // --- Layout: the scene on the left, a panel for the scales on the right.
  const double scale = options.height / 900.0;  // line widths and fonts follow the picture
  const int titleSize = std::max(10, static_cast<int>(std::lround(19 * scale)));
  const int labelSize = std::max(9, static_cast<int>(std::lround(16 * scale)));
  // Wide enough for the longest legend row ("EEE, three occluder edges  (12,345)").
  const double panel = std::clamp(21.0 * labelSize / options.width, 0.20, 0.50);
  // A band above the scene for a two-line caption, so it never covers it.
  const int captionSize = std::max(10, static_cast<int>(std::lround(17 * scale)));
  const double band = std::min(0.3, (2.0 * 1.3 * captionSize + 14.0 * scale) / options.height);
  const double aspect = (1.0 - panel) * options.width / ((1.0 - band) * options.height);
  const CameraPose pose =
      frameCamera(options.view, bounds, aspect, options.azimuth, options.elevation);

  // --- What faces the camera.
  // Irradiance lives on the front side only: a polygon turned away from the
  // camera (or seen edge-on) is never drawn, chosen or not.
  const std::vector<bool> facing = trianglesFacingCamera(mesh, polygonOf, pose);
  for (std::size_t i = 0; i < keep.size(); ++i) keep[i] = keep[i] && facing[i];
  vtkSmartPointer<vtkPolyData> surface = keepTriangles(mesh, keep);
  summary.trianglesShown = static_cast<std::size_t>(surface->GetNumberOfPolys());
  if (summary.trianglesShown == 0)
    throw InputError("nothing to draw: no" + std::string(options.polygons.empty() ? "" : " chosen") +
                     " polygon of '" + options.mesh + "' shows its front side to the camera");
  {
    std::set<long long> shown;
    for (std::size_t i = 0; i < keep.size(); ++i)
      if (keep[i]) shown.insert(polygonOf[i]);
    summary.polygonsShown = shown.size();
  }

  vtkSmartPointer<vtkPolyData> boundaries, events;
  std::array<std::size_t, 7> eventCounts{};
  if (edges != nullptr) {
    const double diagonal = std::hypot(meshBounds[1] - meshBounds[0], meshBounds[3] - meshBounds[2],
                                       meshBounds[5] - meshBounds[4]);
    vtkSmartPointer<vtkPolyData> shownEdges =
        summary.trianglesShown == summary.triangles ? edges
                                                    : edgesOnSurface(edges, surface, 1e-6 * diagonal);
    summary.edgesShown = static_cast<std::size_t>(shownEdges->GetNumberOfLines());
    boundaries = edgesOfTypes(shownEdges, 0, 0);
    events = edgesOfTypes(shownEdges, 1, 6);
    vtkDataArray* eventType = shownEdges->GetCellData()->GetArray("EventType");
    for (vtkIdType i = 0; eventType != nullptr && i < shownEdges->GetNumberOfCells(); ++i) {
      const int type = static_cast<int>(eventType->GetTuple1(i));
      if (type >= 0 && type <= 6) ++eventCounts[static_cast<std::size_t>(type)];
    }
    colourByEventType(events);
  }

  // --- The scene.
  vtkNew<vtkRenderer> sceneRenderer;
  sceneRenderer->SetViewport(0.0, 0.0, 1.0 - panel, 1.0 - band);
  sceneRenderer->SetBackground(kBackground.data());

  vtkNew<vtkPolyDataMapper> surfaceMapper;
  surfaceMapper->SetInputData(surface);
  // Push the triangles back so that the edges lying on them stay visible.
  surfaceMapper->SetResolveCoincidentTopologyToPolygonOffset();
  surfaceMapper->SetRelativeCoincidentTopologyPolygonOffsetParameters(2.0, 4.0);
  vtkNew<vtkActor> surfaceActor;
  surfaceActor->SetMapper(surfaceMapper);
  vtkSmartPointer<vtkColorTransferFunction> colours;
  if (showIrradiance) {
    const FieldStatistics statistics = irradianceStatistics(surface);
    summary.dataRange = statistics.range;
    summary.nonFinite = statistics.nonFinite;
    summary.range = options.range ? *options.range : scaleFor(statistics.range);
    summary.clamped = statistics.anyFinite && (statistics.range.min < summary.range.min ||
                                               statistics.range.max > summary.range.max);
    colours = irradianceColours(summary.range);
    surfaceMapper->SetLookupTable(colours);
    surfaceMapper->UseLookupTableScalarRangeOn();
    surfaceMapper->SetScalarModeToUsePointFieldData();
    surfaceMapper->SelectColorArray("Irradiance");
    surfaceMapper->SetColorModeToMapScalars();
    surfaceMapper->InterpolateScalarsBeforeMappingOn();
    surfaceMapper->ScalarVisibilityOn();
    // Unlit: a pixel's colour is the irradiance the scalar bar reads.
    surfaceActor->GetProperty()->SetAmbient(1.0);
    surfaceActor->GetProperty()->SetDiffuse(0.0);
    surfaceActor->GetProperty()->SetSpecular(0.0);
  } else {
    surfaceMapper->ScalarVisibilityOff();
    surfaceActor->GetProperty()->SetColor(kPlainSurface[0], kPlainSurface[1], kPlainSurface[2]);
    surfaceActor->GetProperty()->SetAmbient(0.35);
    surfaceActor->GetProperty()->SetDiffuse(0.65);
    surfaceActor->GetProperty()->SetSpecular(0.0);
  }
  sceneRenderer->AddActor(surfaceActor);
  if (boundaries != nullptr && boundaries->GetNumberOfLines() > 0)
    sceneRenderer->AddActor(lineActor(boundaries, kEvents[0].colour, std::max(1.0, scale), false));
  if (events != nullptr && events->GetNumberOfLines() > 0)
    sceneRenderer->AddActor(lineActor(events, kEvents[1].colour, std::max(1.0, 2.0 * scale), true));
  if (!lights.empty())
    sceneRenderer->AddActor(lineActor(lightOutlines(lights), kLight, std::max(2.0, 3.0 * scale), false));

  vtkCamera* camera = sceneRenderer->GetActiveCamera();
  camera->SetFocalPoint(pose.focalPoint.data());
  camera->SetPosition(pose.position.data());
  camera->SetViewUp(pose.viewUp.data());
  camera->SetParallelProjection(pose.parallel);
  camera->SetParallelScale(pose.parallelScale);
  camera->SetViewAngle(pose.viewAngle);
  sceneRenderer->ResetCameraClippingRange();

  vtkNew<vtkRenderer> captionRenderer;
  captionRenderer->SetViewport(0.0, 1.0 - band, 1.0 - panel, 1.0);
  captionRenderer->SetBackground(kBackground.data());
  captionRenderer->InteractiveOff();
  vtkNew<vtkTextActor> caption;
  {
    std::ostringstream text;
    text << fs::path(options.mesh).filename().string() << "  |  " << viewName(options.view) << '\n'
         << summary.polygonsShown << " of " << summary.polygons << " polygons, "
         << withThousands(summary.trianglesShown) << " triangles";
    if (edges != nullptr) text << ", " << withThousands(summary.edgesShown) << " edges";
    caption->SetInput(text.str().c_str());
  }
  styleText(caption->GetTextProperty(), captionSize);
  caption->GetTextProperty()->SetVerticalJustificationToTop();
  caption->GetTextProperty()->SetLineSpacing(1.15);
  caption->GetPositionCoordinate()->SetCoordinateSystemToViewport();
  caption->GetPositionCoordinate()->SetValue(10.0 * scale + 2.0,
                                             band * options.height - 7.0 * scale);
  captionRenderer->AddActor2D(caption);

  // --- The panel: the irradiance scale above, the legend below.
  vtkNew<vtkRenderer> panelRenderer;
  panelRenderer->SetViewport(1.0 - panel, 0.0, 1.0, 1.0);
  panelRenderer->SetBackground(kBackground.data());
  panelRenderer->InteractiveOff();

  vtkNew<vtkScalarBarActor> scalarBar;
  if (showIrradiance) {
    scalarBar->SetLookupTable(colours);
    scalarBar->SetTitle("Irradiance (W/m\u00b2)");
    scalarBar->SetNumberOfLabels(6);
    scalarBar->SetLabelFormat("%.4g");
    scalarBar->UnconstrainedFontSizeOn();
    scalarBar->SetTextPositionToSucceedScalarBar();
    styleText(scalarBar->GetTitleTextProperty(), titleSize, true);
    styleText(scalarBar->GetLabelTextProperty(), labelSize);
    scalarBar->SetOrientationToVertical();

    // The title is centred over the whole actor: let it span the panel.
    scalarBar->SetBarRatio(0.17);
    scalarBar->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    scalarBar->GetPositionCoordinate()->SetValue(0.04, 0.50);
    scalarBar->GetPosition2Coordinate()->SetCoordinateSystemToNormalizedViewport();
    scalarBar->GetPosition2Coordinate()->SetValue(0.92, 0.46);
    panelRenderer->AddActor2D(scalarBar);
  }

  {
    std::vector<LegendEntry> entries;
    for (std::size_t type = 0; type < kEvents.size(); ++type)
      if (eventCounts[type] > 0)
        entries.push_back({std::string(kEvents[type].label) + "  (" +
                               withThousands(eventCounts[type]) + ")",
                           kEvents[type].colour});
    if (!lights.empty()) entries.push_back({"light outline (scene)", kLight});
    if (summary.nonFinite > 0) entries.push_back({"no irradiance value", kNoValue, true});
    if (!entries.empty())
      addLegend(panelRenderer, edges != nullptr ? "Discontinuity edges" : "Also drawn", entries,
                options.height, showIrradiance ? 0.55 * options.height : 20.0 * scale, titleSize,
                labelSize);
  }

  // Rendering needs an X server (Debian's VTK has no EGL/OSMesa) and VTK
  // aborts without one: say so instead. Every input check came before.
  const char* display = std::getenv("DISPLAY");
  if (display == nullptr || *display == '\0')
    throw InputError("no X display (DISPLAY is not set): run under 'xvfb-run -a'");
  {
    std::ostringstream notes;
    if (summary.clamped)
      notes << "Colours clamped to the scale:\nthe data spans " << number(summary.dataRange.min)
            << " to " << number(summary.dataRange.max) << " W/m\u00b2\n";
    if (summary.nonFinite > 0)
      notes << withThousands(summary.nonFinite) << " triangle corners have no\nirradiance value (grey)\n";
    if (!notes.str().empty()) {
      vtkNew<vtkTextActor> note;
      std::string text = notes.str();
      text.pop_back();
      note->SetInput(text.c_str());
      styleText(note->GetTextProperty(), labelSize);
      note->GetTextProperty()->SetColor(0.75, 0.75, 0.75);
      note->GetTextProperty()->SetLineSpacing(1.15);
      note->GetPositionCoordinate()->SetCoordinateSystemToViewport();
      note->GetPositionCoordinate()->SetValue(0.6 * labelSize, 0.6 * labelSize);
      panelRenderer->AddActor2D(note);
    }
  }

  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(options.width, options.height);
  window->SetMultiSamples(8);
  window->AddRenderer(sceneRenderer);
  window->AddRenderer(panelRenderer);
  window->AddRenderer(captionRenderer);
  writePicture(window, options.out);
  return summary;
}

}  // namespace penumbra::render
