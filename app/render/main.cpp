// penumbra-render: PNG pictures of penumbra-batch's frame files
// (shared/scene-format.md §2) for people to look at. Only this file catches:
// every failure becomes one `error: MESSAGE` line on standard error.
//
// Exit status: 0 success; 1 bad input (files, polygon ids, no display) or any
// other failure; 2 bad usage.

#include <CLI/CLI.hpp>

#include <vtkLogger.h>
#include <vtkOutputWindow.h>

#include <cstdio>
#include <exception>
#include <iostream>
#include <string>

#include "MeshPicture.h"
#include "RenderOptions.h"

namespace {

constexpr int kExitInput = 1;
constexpr int kExitUsage = 2;

std::string oneLine(std::string text) {
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace penumbra::render;

  CLI::App app{"penumbra-render: a PNG picture of a penumbra-batch frame: the discontinuity mesh "
               "coloured by irradiance, its edges coloured by event type",
               "penumbra-render"};
  app.footer(
      "A polygon is drawn only when its front side (where irradiance is computed) faces the "
      "camera: looking into a room from a high corner (perspective) hides the ceiling and the two "
      "near walls; from the top it hides the ceiling and the walls, seen edge-on. Edges are drawn "
      "where they lie on a drawn polygon. Surfaces are unlit, "
      "so a pixel's colour is the irradiance the scale reads. Needs an X display: run under "
      "'xvfb-run -a' where there is none.\n"
      "Exit status: 0 success, 1 bad input, 2 bad usage.");

  RenderOptions options;
  std::string size = "1200x900", view = "perspective", show = "both", range, polygons;
  app.add_option("mesh", options.mesh, "Triangle mesh, DIR/frame_KKKK.vtp (point data Irradiance)")
      ->required();
  app.add_option("--edges", options.edges, "Discontinuity edges, DIR/frame_KKKK_edges.vtp");
  app.add_option("--out", options.out, "The picture to write (PNG)")->required();
  app.add_option("--size", size, "Picture size WxH in pixels")->capture_default_str();
  app.add_option("--view", view, "Camera: top (parallel, straight down), perspective (from above "
                                 "a corner), front (from -y)")
      ->check(CLI::IsMember({"top", "perspective", "front"}))
      ->capture_default_str();
  app.add_option("--show", show, "What to draw: irradiance, edges (over a grey surface), both")
      ->check(CLI::IsMember({"irradiance", "edges", "both"}))
      ->capture_default_str();
  app.add_option("--polygons", polygons,
                 "Only these PolygonIds, comma separated, A-B for a range (e.g. 0,6-35)");
  app.add_option("--range", range, "Colour scale MIN:MAX in W/m^2 (default: the drawn data's)");
  app.add_option("--scene", options.scene, "Scene file (*.scene.json): outline its lights");
  app.add_option("--azimuth", options.azimuth,
                 "Perspective and front: the camera's direction from the data's centre, degrees "
                 "from +x towards +y (default 225 perspective, 270 front)");
  app.add_option("--elevation", options.elevation,
                 "Perspective and front: the camera's angle above the horizon, degrees "
                 "(default 60 perspective, 0 front)")
      ->check(CLI::Range(-89.0, 89.0));

  try {
    app.parse(argc, argv);
    parseSize(size, options.width, options.height);
    if (!range.empty()) options.range = parseRange(range);
    if (!polygons.empty()) options.polygons = parsePolygonIds(polygons);
    options.view = view == "top" ? View::Top : view == "front" ? View::Front : View::Perspective;
    options.show = show == "irradiance" ? Show::Irradiance
                   : show == "edges"    ? Show::Edges
                                        : Show::Both;
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    std::cerr << "error: " << oneLine(e.what()) << " (see 'penumbra-render --help')\n";
    return kExitUsage;
  } catch (const UsageError& e) {
    std::cerr << "error: " << oneLine(e.what()) << '\n';
    return kExitUsage;
  }

  // Problems are reported as exceptions, one line each (the readers catch
  // VTK's error events); VTK's own multi-line messages would only repeat them.
  vtkOutputWindow::GetInstance()->SetDisplayMode(vtkOutputWindow::NEVER);
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  try {
    const PictureSummary summary = renderPicture(options);
    std::cerr << "render: wrote " << options.out << " (" << options.width << "x" << options.height
              << "): " << summary.polygonsShown << " of " << summary.polygons << " polygons, "
              << summary.trianglesShown << " of " << summary.triangles << " triangles, "
              << summary.edgesShown << " of " << summary.edges << " edges";
    if (options.show != Show::Edges) {
      std::cerr << ", irradiance scale " << summary.range.min << ":" << summary.range.max;
      if (summary.nonFinite > 0) std::cerr << ", " << summary.nonFinite << " corners without a value";
    }
    std::cerr << '\n';
    return 0;
  } catch (const UsageError& e) {
    std::cerr << "error: " << oneLine(e.what()) << '\n';
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "error: " << oneLine(e.what()) << '\n';
    return kExitInput;
  }
}
