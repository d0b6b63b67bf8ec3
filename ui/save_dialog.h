// The file questions every "Save as", export and open asks, in one place; each starts in the
// folder the last one chose a file in.
#pragma once
#include <QString>

class QWidget;

namespace scaffold::ui {

// The folder the last file question chose a file in (remembered across starts, QSettings
// "files/folder"); empty before any.
QString lastFolder();
// Where a file question starts: lastFolder(), or before any the Documents folder (the home
// folder if there is none). Not the working directory: under `make run` it was the source
// tree, and Save As offered to save beside the build folders.
QString startFolder();

// Asks where to save (a file dialog in save mode, starting at `start`, listing `filter`). A bare
// name as `start` ("run12.mp4"), or none, starts in startFolder(); a path where it says. A name typed
// without an extension gets `suffix` (e.g. "json"), so that the file shows under that filter
// when it is opened again; the overwrite question is asked for the full name. Empty if
// cancelled.
QString askSaveFileName(QWidget* parent, const QString& title, const QString& start, const QString& filter,
                        const QString& suffix);

// Asks which file to open, starting in startFolder(). Empty if cancelled.
QString askOpenFileName(QWidget* parent, const QString& title, const QString& filter);

}  // namespace scaffold::ui
