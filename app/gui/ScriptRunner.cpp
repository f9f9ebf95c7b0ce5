#include "ScriptRunner.h"

#include <QAction>
#include <QCheckBox>
#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QKeySequence>
#include <QRegularExpression>
#include <QSpinBox>
#include <QTextStream>
#include <QTimer>
#include <cstdio>

#include "MainWindow.h"

namespace penumbra::gui {

ScriptRunner::ScriptRunner(MainWindow& window, ScriptOptions options)
    : window_(window), options_(std::move(options)) {
  if (options_.outputDir.isEmpty()) options_.outputDir = ".";
  QDir().mkpath(options_.outputDir);
}

QString ScriptRunner::scriptPath(const QString& path) const {
  return QFileInfo(path).isAbsolute() ? path : QFileInfo(options_.script).absoluteDir().filePath(path);
}

QString ScriptRunner::outputPath(const QString& path) const {
  return QFileInfo(path).isAbsolute() ? path : QDir(options_.outputDir).filePath(path);
}

bool ScriptRunner::waitIdle(int timeoutSeconds) {
  QElapsedTimer clock;
  clock.start();
  while (window_.isBusy()) {
    QEventLoop loop;
    QObject::connect(&window_, &MainWindow::computationFinished, &loop, &QEventLoop::quit);
    QTimer::singleShot(200, &loop, &QEventLoop::quit);
    loop.exec();
    if (clock.elapsed() > timeoutSeconds * 1000) return false;
  }
  // Let the queued progress updates and the repaint through.
  QCoreApplication::processEvents();
  return true;
}

bool ScriptRunner::compareWithBaseline(const QString& name, const QString& output, QString& error) {
  const QString baselinePath = QDir(options_.baselineDir).filePath(name + ".png");
  QImage baseline(baselinePath), actual(output);
  if (baseline.isNull()) {
    error = "no baseline " + baselinePath + " (output kept: " + output + ")";
    return false;
  }
  if (actual.isNull() || actual.size() != baseline.size()) {
    error = QString("screenshot %1 is %2x%3, baseline %4 is %5x%6")
                .arg(output)
                .arg(actual.width())
                .arg(actual.height())
                .arg(baselinePath)
                .arg(baseline.width())
                .arg(baseline.height());
    return false;
  }
  baseline = baseline.convertToFormat(QImage::Format_RGB32);
  actual = actual.convertToFormat(QImage::Format_RGB32);
  QImage difference(actual.size(), QImage::Format_RGB32);
  long differing = 0;
  for (int y = 0; y < actual.height(); ++y)
    for (int x = 0; x < actual.width(); ++x) {
      const QRgb a = actual.pixel(x, y), b = baseline.pixel(x, y);
      const int d = std::max({std::abs(qRed(a) - qRed(b)), std::abs(qGreen(a) - qGreen(b)), std::abs(qBlue(a) - qBlue(b))});
      const bool differs = d > options_.pixelTolerance;
      differing += differs ? 1 : 0;
      difference.setPixel(x, y, differs ? qRgb(255, 0, 255) : qRgb(qGray(a) / 3, qGray(a) / 3, qGray(a) / 3));
    }
  const double fraction = static_cast<double>(differing) / (static_cast<double>(actual.width()) * actual.height());
  std::fprintf(stderr, "script: %s: %.4f%% of pixels differ from the baseline (threshold %.4f%%)\n",
               qPrintable(name), 100 * fraction, 100 * options_.threshold);
  if (fraction > options_.threshold) {
    const QString diffPath = QDir(options_.outputDir).filePath(name + ".diff.png");
    difference.save(diffPath, "PNG");
    error = QString("%1 differs from %2 in %3% of its pixels (threshold %4%); output %5, difference %6")
                .arg(output)
                .arg(baselinePath)
                .arg(100 * fraction, 0, 'f', 3)
                .arg(100 * options_.threshold, 0, 'f', 3)
                .arg(output)
                .arg(diffPath);
    return false;
  }
  return true;
}

bool ScriptRunner::execute(const QStringList& w, QString& error) {
  const QString& command = w[0];
  auto need = [&](int n) {
    if (w.size() - 1 >= n) return true;
    error = command + " needs " + QString::number(n) + " argument(s)";
    return false;
  };
  auto afterCompute = [&]() {
    if (cancelNext_) {
      cancelNext_ = false;
      window_.cancelComputation();
    }
    if (!waitIdle()) {
      error = "timed out waiting for the computation";
      return false;
    }
    return true;
  };
  if (command == "open") {
    if (!need(1)) return false;
    window_.openScene(scriptPath(w[1]));
    return afterCompute();
  }
  if (command == "frame") {
    if (!need(1)) return false;
    window_.setFrame(w[1].toInt());
    return afterCompute();
  }
  if (command == "step") {
    window_.stepForward();
    return afterCompute();
  }
  if (command == "back") {
    window_.stepBack();
    return afterCompute();
  }
  if (command == "wait") return afterCompute();
  if (command == "select") {
    if (!need(1)) return false;
    if (!window_.selectObjectByName(w[1])) {
      error = window_.statusText();
      return false;
    }
    return true;
  }
  if (command == "nudge") {
    if (!need(4)) return false;
    if (!window_.selectObjectByName(w[1]) || window_.selectedObject() < 0) {
      error = "no dynamic object '" + w[1] + "'";
      return false;
    }
    if (!window_.nudgeObject(window_.selectedObject(), w[2].toDouble(), w[3].toDouble(), w[4].toDouble(),
                             w.size() > 5 ? w[5].toDouble() : 0.0, w.size() > 6 ? w[6].toDouble() : 1.0)) {
      error = window_.statusText();
      return false;
    }
    return afterCompute();
  }
  if (command == "key" || command == "press") {
    // The window's action with that shortcut, as if the key were pressed;
    // `press` goes on without waiting for what it starts.
    if (!need(1)) return false;
    const QKeySequence sequence(w[1]);
    for (QAction* action : window_.findChildren<QAction*>())
      if (action->isEnabled() && action->shortcuts().contains(sequence)) {
        action->trigger();
        return command == "press" || afterCompute();
      }
    error = "no action on the key '" + w[1] + "'";
    return false;
  }
  if (command == "reset-pose") {
    window_.resetObjectPose();
    return afterCompute();
  }
  if (command == "cancel-next") {
    cancelNext_ = true;
    return true;
  }
  if (command == "layer") {
    if (!need(2)) return false;
    const Layer layer = layerFromName(w[1].toStdString());
    if (layer == Layer::Count) {
      error = "no layer '" + w[1] + "'";
      return false;
    }
    window_.setLayerVisible(layer, w[2] == "on");
    return true;
  }
  if (command == "surfaces") {
    if (!need(1)) return false;
    if (w[1] == "all") window_.setSurfaceFilterMode(0);
    else if (w[1] == "voxel") window_.setSurfaceFilterMode(2);
    else if (w[1] == "light" && need(2)) {
      if (auto* spin = window_.findChild<QSpinBox*>("lightSpin")) spin->setValue(w[2].toInt());
      window_.setSurfaceFilterMode(1);
    } else if (w[1] == "object" && need(2)) {
      if (auto* spin = window_.findChild<QSpinBox*>("objectSpin")) spin->setValue(w[2].toInt());
      window_.setSurfaceFilterMode(3);
    } else {
      error = "surfaces all|light N|voxel|object N";
      return false;
    }
    return true;
  }
  if (command == "grey") {
    if (!need(1)) return false;
    if (auto* box = window_.findChild<QCheckBox*>("greyCheck")) box->setChecked(w[1] == "on");
    return true;
  }
  if (command == "isolux-levels") {
    if (!need(1)) return false;
    if (auto* spin = window_.findChild<QSpinBox*>("isoluxSpin")) spin->setValue(w[1].toInt());
    return true;
  }
  if (command == "reset-camera") {
    window_.resetCamera();
    return true;
  }
  if (command == "pick") {
    if (!need(4)) return false;
    if (!window_.pickPoint(w[1].toDouble(), w[2].toDouble(), w[3].toDouble(), w[4].toInt())) {
      error = "pick failed: " + window_.inspectorText();
      return false;
    }
    return true;
  }
  if (command == "click") {
    if (!need(2)) return false;
    if (!window_.pickAtPixel(w[1].toInt(), w[2].toInt())) {
      error = "nothing picked at that pixel";
      return false;
    }
    return true;
  }
  if (command == "voxel") {
    if (!need(1)) return false;
    if (!window_.pickVoxel(w[1].toInt())) {
      error = "no voxel " + w[1];
      return false;
    }
    return true;
  }
  if (command == "grid") {
    if (!need(1)) return false;
    if (!window_.computeCalculationGrid(w[1].toInt(), w.size() > 2 ? w[2].toDouble() : 0.0)) {
      error = "grid failed: " + QString::fromStdString(window_.calculationGrid().error);
      return false;
    }
    return true;
  }
  if (command == "export-grid") {
    if (!need(1)) return false;
    if (!window_.exportGridCsv(outputPath(w[1]))) {
      error = window_.statusText();
      return false;
    }
    return true;
  }
  if (command == "export-mesh") {
    if (!need(1)) return false;
    if (!window_.exportMeshVtp(outputPath(w[1]))) {
      error = window_.statusText();
      return false;
    }
    return true;
  }
  if (command == "screenshot") {
    if (!need(1)) return false;
    const QString output = outputPath(w[1] + ".png");
    if (!window_.saveViewScreenshot(output)) {
      error = "cannot write " + output;
      return false;
    }
    return options_.baselineDir.isEmpty() || compareWithBaseline(w[1], output, error);
  }
  if (command == "window-screenshot") {
    if (!need(1)) return false;
    if (!window_.saveWindowScreenshot(outputPath(w[1]))) {
      error = "cannot write " + outputPath(w[1]);
      return false;
    }
    return true;
  }
  if (command == "expect-status" || command == "expect-inspector" || command == "expect-error") {
    if (!need(1)) return false;
    const QString pattern = QStringList(w.mid(1)).join(' ');
    const QString text = command == "expect-status"    ? window_.statusText()
                         : command == "expect-error" ? window_.lastError()
                                                     : window_.inspectorText();
    if (!QRegularExpression(pattern).match(text).hasMatch()) {
      error = command + ": '" + text + "' does not match '" + pattern + "'";
      return false;
    }
    std::fprintf(stderr, "script: %s: %s\n", qPrintable(command), qPrintable(text.section('\n', 0, 0)));
    return true;
  }
  if (command == "expect-grid-points") {
    if (!need(2)) return false;
    const auto n = static_cast<long>(window_.calculationGrid().points.size());
    if (!window_.calculationGrid().ok || n < w[1].toLong() || n > w[2].toLong()) {
      error = QString("the grid has %1 points, not %2..%3").arg(n).arg(w[1]).arg(w[2]);
      return false;
    }
    return true;
  }
  if (command == "expect-file") {
    if (!need(2)) return false;
    const QFileInfo info(outputPath(w[1]));
    if (!info.exists() || info.size() < w[2].toLongLong()) {
      error = QString("%1: %2").arg(info.filePath(), info.exists() ? QString("only %1 bytes").arg(info.size()) : "missing");
      return false;
    }
    return true;
  }
  if (command == "expect-frames") {
    if (!need(1)) return false;
    if (window_.frameCount() != w[1].toInt()) {
      error = QString("the scene has %1 frames, not %2").arg(window_.frameCount()).arg(w[1]);
      return false;
    }
    return true;
  }
  error = "unknown command '" + command + "'";
  return false;
}

int ScriptRunner::run() {
  QFile file(options_.script);
  if (!file.open(QIODevice::ReadOnly | QIODevice::Text)) {
    std::fprintf(stderr, "error: cannot read script '%s'\n", qPrintable(options_.script));
    return 2;
  }
  QTextStream in(&file);
  int number = 0, failures = 0;
  while (!in.atEnd()) {
    ++number;
    const QString line = in.readLine().section('#', 0, 0).trimmed();
    if (line.isEmpty()) continue;
    const QStringList words = line.split(QRegularExpression("\\s+"));
    QCoreApplication::processEvents();
    QString error;
    if (!execute(words, error)) {
      ++failures;
      std::fprintf(stderr, "script:%d: %s: %s\n", number, qPrintable(line), qPrintable(error));
      if (words[0] == "open" || words[0] == "frame" || words[0] == "step" || words[0] == "nudge" || words[0] == "key" ||
          words[0] == "press")
        break;  // the rest depends on it
    }
  }
  std::fprintf(stderr, "script: %s: %s\n", qPrintable(QFileInfo(options_.script).fileName()),
               failures == 0 ? "all commands passed" : qPrintable(QString("%1 failure(s)").arg(failures)));
  return failures == 0 ? 0 : 1;
}

}  // namespace penumbra::gui
