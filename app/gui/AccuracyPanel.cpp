#include "AccuracyPanel.h"

#include <QComboBox>
#include <QFileInfo>
#include <QFutureWatcher>
#include <QHBoxLayout>
#include <QLabel>
#include <QMetaObject>
#include <QPointer>
#include <QProgressBar>
#include <QPushButton>
#include <QVBoxLayout>
#include <QVTKOpenGLNativeWidget.h>
#include <QtConcurrent/QtConcurrentRun>
#include <vtkChartXY.h>
#include <vtkContextScene.h>
#include <vtkContextView.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

#include <atomic>
#include <cstdio>
#include <memory>

#include "PenumbraSceneIO.h"
#include "StudyCharts.h"
#include "scene/SceneError.h"
#include "study/AccuracyStudy.h"
#include "study/StudySummary.h"
#include "study/TradeOff.h"

namespace penumbra::gui {

namespace {

struct StudyOutcome {
  bool ok = false;
  bool cancelled = false;
  std::string error;
  std::vector<study::MethodSummary> summaries;
};

const char* const kPointSets[] = {"vertices", "probe", "boundary"};
const char* const kPointSetNames[] = {"mesh vertices", "random points", "near shadow boundaries"};

}  // namespace

struct AccuracyPanel::Impl {
  QString file;
  int frame = 0;
  int points = 300;
  std::atomic<bool> stop{false};
  bool heldBack = false;
  bool asked = false;  ///< compute() came while held back
  QFutureWatcher<StudyOutcome> watcher;
  StudyOutcome last;
  QString summary;

  QPushButton* computeButton = nullptr;
  QPushButton* cancelButton = nullptr;
  QProgressBar* progress = nullptr;
  QComboBox* pointSet = nullptr;
  QComboBox* statistic = nullptr;
  QLabel* text = nullptr;
  QVTKOpenGLNativeWidget* chartWidget = nullptr;
  vtkNew<vtkGenericOpenGLRenderWindow> renderWindow;
  vtkNew<vtkContextView> view;
  vtkNew<vtkChartXY> chart;

  void redraw() {
    if (!last.ok) return;
    const std::string set = kPointSets[pointSet->currentIndex()];
    const std::string stat = statistic->currentText().toStdString();
    charts::fillErrorTimeChart(chart, last.summaries, set, stat,
                               QFileInfo(file).fileName().toStdString() + ": " + kPointSetNames[pointSet->currentIndex()]);
    const study::TradeOff t = study::answerTradeOff(last.summaries, set, stat);
    char line[400];
    if (t.monteCarloErrorInExactTime.available && t.monteCarloSecondsToTarget.available)
      std::snprintf(line, sizeof line,
                    "One exact %s frame: %.3g s, exact values. Monte Carlo in that time: %.2g %% %s error%s; "
                    "to reach 1 %%: %.3g s%s, %.3gx the exact frame.",
                    t.exactIsIncremental ? "incremental" : "(from scratch)", t.exactSeconds,
                    100.0 * t.monteCarloErrorInExactTime.value, stat.c_str(),
                    t.monteCarloErrorInExactTime.extrapolated ? " (extrapolated)" : "",
                    t.monteCarloSecondsToTarget.value,
                    t.monteCarloSecondsToTarget.extrapolated ? " (extrapolated)" : "", t.timesLongerThanExact);
    else
      std::snprintf(line, sizeof line, "Not enough Monte Carlo points to compare.");
    summary = QString::fromUtf8(line);
    text->setText(summary);
    renderWindow->Render();
  }
};

AccuracyPanel::AccuracyPanel(QWidget* parent) : QWidget(parent), impl_(std::make_unique<Impl>()) {
  Impl& d = *impl_;
  auto* layout = new QVBoxLayout(this);
  auto* controls = new QHBoxLayout;
  d.computeButton = new QPushButton("Compute");
  d.computeButton->setObjectName("accuracy-compute");
  d.computeButton->setToolTip("Measure exact, refined, uniform and Monte Carlo lighting of this frame and the next");
  d.cancelButton = new QPushButton("Cancel");
  d.cancelButton->hide();
  d.pointSet = new QComboBox;
  for (const char* name : kPointSetNames) d.pointSet->addItem(name);
  d.statistic = new QComboBox;
  d.statistic->addItems({"p99", "mean", "max"});
  controls->addWidget(d.computeButton);
  controls->addWidget(d.cancelButton);
  controls->addWidget(d.pointSet);
  controls->addWidget(d.statistic);
  layout->addLayout(controls);
  d.progress = new QProgressBar;
  d.progress->setRange(0, 1000);
  d.progress->hide();
  layout->addWidget(d.progress);
  d.chartWidget = new QVTKOpenGLNativeWidget;
  d.chartWidget->setRenderWindow(d.renderWindow);
  d.view->SetRenderWindow(d.renderWindow);
  d.view->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
  d.view->GetScene()->AddItem(d.chart);
  d.chartWidget->setMinimumSize(360, 260);
  layout->addWidget(d.chartWidget, 1);
  d.text = new QLabel("Compute to measure what accuracy costs in time on this scene.");
  d.text->setObjectName("accuracy-summary");
  d.text->setWordWrap(true);
  layout->addWidget(d.text);

  connect(d.computeButton, &QPushButton::clicked, this, &AccuracyPanel::compute);
  connect(d.cancelButton, &QPushButton::clicked, this, &AccuracyPanel::cancel);
  connect(d.pointSet, QOverload<int>::of(&QComboBox::currentIndexChanged), this, [this]() { impl_->redraw(); });
  connect(d.statistic, QOverload<int>::of(&QComboBox::currentIndexChanged), this, [this]() { impl_->redraw(); });
  connect(&d.watcher, &QFutureWatcher<StudyOutcome>::finished, this, [this]() {
    Impl& m = *impl_;
    StudyOutcome outcome = m.watcher.result();
    m.progress->hide();
    m.cancelButton->hide();
    m.computeButton->setEnabled(true);
    if (outcome.ok) {
      m.last = std::move(outcome);
      m.redraw();
    } else {
      m.text->setText(outcome.cancelled ? "Cancelled." : "Error: " + QString::fromStdString(outcome.error));
    }
    Q_EMIT studyFinished(m.last.ok && outcome.error.empty() && !outcome.cancelled);
  });
}

AccuracyPanel::~AccuracyPanel() {
  // The worker must not outlive the panel it reports to.
  impl_->stop = true;
  impl_->watcher.waitForFinished();
}

void AccuracyPanel::setScene(const QString& file, int frame) {
  impl_->file = file;
  impl_->frame = frame;
}

bool AccuracyPanel::isBusy() const { return impl_->watcher.isRunning() || impl_->asked; }

void AccuracyPanel::setHeldBack(bool held) {
  impl_->heldBack = held;
  if (!held && impl_->asked) {
    impl_->asked = false;
    compute();
  }
}
QString AccuracyPanel::summaryText() const { return impl_->summary; }
void AccuracyPanel::setPoints(int points) { impl_->points = points; }

void AccuracyPanel::cancel() {
  impl_->stop = true;
  impl_->asked = false;
}

void AccuracyPanel::compute() {
  Impl& d = *impl_;
  if (d.watcher.isRunning() || d.file.isEmpty()) return;
  if (d.heldBack) {
    d.asked = true;
    d.text->setText("The study starts when the frame being computed is done.");
    return;
  }
  d.stop = false;
  d.computeButton->setEnabled(false);
  d.cancelButton->show();
  d.progress->setValue(0);
  d.progress->show();
  const std::string file = d.file.toStdString();
  const int frame = d.frame;
  const int points = d.points;
  QPointer<AccuracyPanel> target(this);
  std::atomic<bool>* stop = &d.stop;
  d.watcher.setFuture(QtConcurrent::run([file, frame, points, target, stop]() {
    StudyOutcome outcome;
    try {
      const Scene scene = loadSceneWithVTKMeshes(file).scene;
      study::AccuracyStudyOptions options;
      options.firstFrame = frame;
      options.lastFrame = std::min(frame + 1, scene.frameCount() - 1);
      options.probePoints = options.boundaryPoints = options.vertexPoints = points;
      options.uniformSpacings = {0.4, 0.2, 0.1};
      options.raysPerPoint = {16, 64, 256, 1024};
      options.fullEveryFrame = false;  // the first frame is built from scratch anyway
      options.imagePixels = 0;
      // Reports to the window only when the stage or the percentage changes.
      auto lastSent = std::make_shared<std::pair<std::string, int>>("", -1);
      options.progress = [target, stop, lastSent](const std::string& stage, double fraction) {
        const int permille = static_cast<int>(1000 * fraction);
        if (stage == lastSent->first && permille / 5 == lastSent->second / 5) return !stop->load();
        *lastSent = {stage, permille};
        const QString name = QString::fromStdString(stage);
        QMetaObject::invokeMethod(
            target.data(),
            [target, name, fraction]() {
              if (!target) return;
              target->impl_->progress->setValue(static_cast<int>(1000 * fraction));
              target->impl_->progress->setFormat(name + "  %p%");
            },
            Qt::QueuedConnection);
        return !stop->load();
      };
      outcome.summaries = study::summarizeByMethod(study::runAccuracyStudy(scene, options).rows);
      outcome.ok = true;
    } catch (const OperationCancelled&) {
      outcome.cancelled = true;
    } catch (const std::exception& e) {
      outcome.error = e.what();
    }
    return outcome;
  }));
}

}  // namespace penumbra::gui
