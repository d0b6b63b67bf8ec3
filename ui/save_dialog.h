// The save-file question every "Save as" and export asks, in one place.
#pragma once
#include <QString>

class QWidget;

namespace scaffold::ui {

// Asks where to save (a file dialog in save mode, starting at `start`, listing `filter`).
// A name typed without an extension gets `suffix` (e.g. "json"), so that the file shows under
// that filter when it is opened again; the overwrite question is asked for the full name.
// Empty if cancelled.
QString askSaveFileName(QWidget* parent, const QString& title, const QString& start, const QString& filter,
                        const QString& suffix);

}  // namespace scaffold::ui
