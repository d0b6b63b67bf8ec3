#include "ui/video_export.h"

#include <QEventLoop>
#include <QFileInfo>
#include <QMessageBox>
#include <QProgressDialog>

#include "ui/background_task.h"
#include "ui/video.h"

namespace scaffold::ui {

bool exportRunVideo(QWidget* parent, const QString& path, const sim::Teaching& teaching, const core::RunRecord& run,
                    bool by_selection, QString* message) {
  // Copies: the window may go on changing the teaching while the worker draws.
  core::Session names;  // what the writer reads of a session: the primitives and settings
  names.primitives = teaching.learner().primitives();
  names.config = teaching.learner().config();
  const core::RunRecord shown = run;
  const sim::Track track = teaching.arena().track();
  const int frames = static_cast<int>(shown.trace.size());
  QProgressDialog dlg(QObject::tr("Writing %1...").arg(QFileInfo(path).fileName()), QObject::tr("Cancel"), 0, frames, parent);
  dlg.setWindowModality(Qt::WindowModal);
  dlg.setMinimumDuration(300);
  BackgroundTask task;
  QEventLoop loop;
  BackgroundTask::Result result = BackgroundTask::Result::Done;
  QString error;
  QObject::connect(&task, &BackgroundTask::progress, &dlg, [&](int k) {
    dlg.setValue(k);
    if (dlg.wasCanceled()) task.cancel();
  });
  task.start(
      [&](const BackgroundTask::Control& c) {
        VideoOptions opt;
        opt.by_selection = by_selection;
        opt.progress = [&c](int k, int) {
          *c.done = k;
          return !c.cancelled();
        };
        writeRunVideo(path.toStdString(), names, track, shown, opt);
      },
      [&](BackgroundTask::Result r, const QString& e) {
        result = r, error = e;
        loop.quit();
      });
  if (task.running()) loop.exec();
  dlg.reset();
  if (result == BackgroundTask::Result::Done) {
    *message = QObject::tr("Wrote %1 (%2 frames at 30 fps)").arg(path).arg(frames);
    return true;
  }
  if (result == BackgroundTask::Result::Failed) QMessageBox::warning(parent, QObject::tr("Export video"), error);
  *message = result == BackgroundTask::Result::Cancelled ? QObject::tr("Video export cancelled.") : QObject::tr("Video export failed.");
  return false;
}

}  // namespace scaffold::ui
