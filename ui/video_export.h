// Exporting a run as a video from the window: ui/video's writer on a worker thread (its own
// OSMesa context, on copies of what it draws) behind a modal progress dialog that cancels.
#pragma once
#include <QString>

#include "sim/teaching.h"

class QWidget;

namespace scaffold::ui {

// Writes `run` of the teaching session to `path`. Returns true when written; `message` gets
// what to tell the user either way (a failure is also shown in a message box).
bool exportRunVideo(QWidget* parent, const QString& path, const sim::Teaching& teaching, const core::RunRecord& run,
                    bool by_selection, QString* message);

}  // namespace scaffold::ui
