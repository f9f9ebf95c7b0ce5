#pragma once
// Drives a MainWindow from a script, as a person would with the mouse:
// open a scene, step frames, toggle views, pick, lay a grid, export, take
// screenshots and compare them with baselines (f3d style: a fixed window
// size, a pixel threshold, the output kept). For the tests under Xvfb
// (tests/gui/) and for making the README pictures.
//
// One command per line, `#` starts a comment:
//   open PATH | frame K | step | back | wait | cancel-next
//   select OBJECT              (a dynamic object by name or index, or none)
//   nudge OBJECT DX DY DZ [DEGREES [SCALE]]  (move it off its pose, metres)
//   key SEQUENCE               (trigger the window's action on that key, e.g.
//                               Shift+Right, PgUp, ], +; waits for what it
//                               starts) | press SEQUENCE (the same, not
//                               waiting) | reset-pose
//   layer NAME on|off          (edges, surfaces, voxels, motion-volume,
//                               modified-regions, classification, isolux, grid)
//   surfaces all|light N|voxel | grey on|off | isolux-levels N | reset-camera
//   pick X Y Z POLYGON | click X Y | voxel V | grid POLYGON [SPACING]
//   export-grid PATH | export-mesh PATH
//   screenshot NAME            (the 3D view to OUTPUT/NAME.png, compared with
//                               BASELINES/NAME.png when baselines are given)
//   window-screenshot PATH     (the whole window)
//   expect-status REGEX | expect-inspector REGEX | expect-error REGEX
//   expect-grid-points MIN MAX | expect-frames N | expect-file PATH MIN_BYTES
// Relative paths are relative to the script's folder (OUTPUT for outputs).

#include <QObject>
#include <QString>
#include <QStringList>

namespace penumbra::gui {

class MainWindow;

struct ScriptOptions {
  QString script;
  QString outputDir;     ///< screenshots and exports; default "."
  QString baselineDir;   ///< empty: no comparison
  double threshold = 0.01;  ///< largest fraction of pixels allowed to differ
  int pixelTolerance = 40;  ///< a pixel differs when a channel differs by more
};

class ScriptRunner : public QObject {
  Q_OBJECT
 public:
  ScriptRunner(MainWindow& window, ScriptOptions options);
  /// Runs every line; returns the exit status (0: all passed). Failures are
  /// printed to stderr as `script:LINE: ...`.
  int run();

 private:
  bool execute(const QStringList& words, QString& error);
  bool waitIdle(int timeoutSeconds = 300);
  bool compareWithBaseline(const QString& name, const QString& output, QString& error);
  QString scriptPath(const QString& path) const;
  QString outputPath(const QString& path) const;

  MainWindow& window_;
  ScriptOptions options_;
  bool cancelNext_ = false;
};

}  // namespace penumbra::gui
