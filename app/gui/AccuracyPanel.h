#pragma once
// The accuracy panel: what accuracy costs in time on the loaded scene (issue
// 7). On demand it runs the accuracy study (algorithms/study) in a worker
// thread on the shown frame and the next, with a small number of points so
// that it takes about as long as a few frames, and draws error against time
// per frame (log–log, Pareto front) with VTK's charts; a line of text says
// what Monte Carlo reaches in the time of one exact incremental frame.

#include <QString>
#include <QWidget>
#include <memory>

namespace penumbra::gui {

class AccuracyPanel : public QWidget {
  Q_OBJECT

 public:
  explicit AccuracyPanel(QWidget* parent = nullptr);
  ~AccuracyPanel() override;

  /// The scene and frame the next study is run on.
  void setScene(const QString& file, int frame);
  /// Running, or asked for while held back (setHeldBack).
  bool isBusy() const;
  /// While held back (the window computes a frame) a study asked for waits
  /// and starts when released: CGAL is built without thread support, so no
  /// two threads may run geometry at once.
  void setHeldBack(bool held);
  /// The trade-off line (empty before a study).
  QString summaryText() const;
  /// Probe points per point set (default 300).
  void setPoints(int points);

 public Q_SLOTS:
  /// Starts the study (nothing when one runs or no scene is set; later when
  /// held back).
  void compute();
  void cancel();

 Q_SIGNALS:
  void studyFinished(bool ok);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace penumbra::gui
