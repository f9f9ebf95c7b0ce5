// penumbra: the desktop app. See the exact soft shadows of a scene, step and
// play its frames through the incremental update, debug the visibility
// events, and take a lighting engineer's grid. Built on the filter pipeline
// (filters/); Qt5 widgets over QVTKOpenGLNativeWidget.

#include <QApplication>
#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>
#include <QSurfaceFormat>
#include <QTimer>
#include <QVTKOpenGLNativeWidget.h>

#include <cstdio>

#include "MainWindow.h"
#include "ScriptRunner.h"

namespace {

/// The default scene: data/office-145.scene.json of the source tree, or
/// beside the executable's tree when installed elsewhere.
QString defaultScene() {
  const QString built = QStringLiteral(PENUMBRA_DEFAULT_SCENE);
  if (QFileInfo::exists(built)) return built;
  const QString beside = QDir(QCoreApplication::applicationDirPath()).filePath("../share/penumbra/office-145.scene.json");
  return QFileInfo::exists(beside) ? beside : built;
}

}  // namespace

int main(int argc, char* argv[]) {
  // Before QApplication (3D Slicer's and VTK's advice for QVTKOpenGLNativeWidget).
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  QApplication::setApplicationName("penumbra");
  QApplication::setApplicationVersion("0.1");

  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Exact soft shadows by discontinuity meshing (Loscos & Drettakis 1997), updated incrementally when objects "
      "move.\nWithout SCENE, opens the default scene " + defaultScene() + ".");
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument("scene", "A scene file (*.scene.json, shared/scene-format.md).", "[SCENE]");
  QCommandLineOption frameOption("frame", "Show frame K first (default 0).", "K", "0");
  QCommandLineOption sizeOption("size", "Window size (default 1280x800).", "WxH", "1280x800");
  QCommandLineOption scriptOption("script", "Run a test script (see app/gui/ScriptRunner.h) and exit with its status.",
                                  "FILE");
  QCommandLineOption outputOption("output", "Folder for the script's screenshots and exports (default .).", "DIR", ".");
  QCommandLineOption baselineOption("baselines", "Compare the script's screenshots with DIR/NAME.png.", "DIR");
  QCommandLineOption thresholdOption("threshold", "Largest fraction of differing pixels (default 0.01).", "F", "0.01");
  QCommandLineOption layersOption("layers", "Views shown at start, comma separated (edges, surfaces, voxels, "
                                  "motion-volume, modified-regions, classification, isolux, grid).", "LIST");
  // Asking for less (issue 9); without these, the complete exact result.
  QCommandLineOption lightsOption("lights", "Only these lights (indices, comma separated): the others cast nothing "
                                  "and add nothing to the irradiance.", "LIST");
  QCommandLineOption receiversOption("receivers", "Only these receivers (PolygonIds, comma separated): exact on them; "
                                     "the others keep their boundary and show irradiance 0 (not computed).", "LIST");
  QCommandLineOption boundariesOption("boundaries-only", "Quick preview: only the maximal umbra/penumbra boundaries "
                                      "(no non-emitter EV, EEE or horizon events; not exact inside penumbrae).");
  parser.addOptions({frameOption, sizeOption, scriptOption, outputOption, baselineOption, thresholdOption, layersOption,
                     lightsOption, receiversOption, boundariesOption});
  parser.process(app);

  int width = 1280, height = 800;
  {
    const QStringList parts = parser.value(sizeOption).split('x');
    bool okW = false, okH = false;
    if (parts.size() == 2) {
      width = parts[0].toInt(&okW);
      height = parts[1].toInt(&okH);
    }
    if (!okW || !okH || width < 200 || height < 150) {
      std::fprintf(stderr, "error: --size '%s': expected WxH, at least 200x150\n", qPrintable(parser.value(sizeOption)));
      return 2;
    }
  }
  penumbra::gui::MainWindow window;
  window.resize(width, height);
  window.setMeshingRequest(parser.value(lightsOption), parser.value(receiversOption), parser.isSet(boundariesOption));
  for (const QString& name : parser.value(layersOption).split(',', Qt::SkipEmptyParts)) {
    const auto layer = penumbra::gui::layerFromName(name.toStdString());
    if (layer == penumbra::gui::Layer::Count) {
      std::fprintf(stderr, "error: --layers: no view '%s'\n", qPrintable(name));
      return 2;
    }
    window.setLayerVisible(layer, true);
  }
  window.show();

  if (parser.isSet(scriptOption)) {
    // Scripts drive the app themselves (their first command opens a scene).
    qputenv("PENUMBRA_GUI_NO_DIALOGS", "1");
    penumbra::gui::ScriptOptions options;
    options.script = parser.value(scriptOption);
    options.outputDir = parser.value(outputOption);
    options.baselineDir = parser.value(baselineOption);
    options.threshold = parser.value(thresholdOption).toDouble();
    int status = 0;
    QTimer::singleShot(0, [&]() {
      penumbra::gui::ScriptRunner runner(window, options);
      status = runner.run();
      app.exit(status);
    });
    app.exec();
    return status;
  }

  const QStringList positional = parser.positionalArguments();
  const QString scene = positional.isEmpty() ? defaultScene() : positional.front();
  const int frame = parser.value(frameOption).toInt();
  window.openScene(scene);
  if (frame > 0) {
    QObject::connect(&window, &penumbra::gui::MainWindow::computationFinished, &window, [&window, frame]() {
      static bool done = false;
      if (!done) {
        done = true;
        window.setFrame(frame);
      }
    });
  }
  return app.exec();
}
