// The window's study log (core::StudyLog, `scaffold --study-log FILE`): the window's clocks,
// the names of its events, and the watching of the window's parts that are not teaching steps
// of their own (undo and redo, the driving keys, what is shown, selected and suggested,
// evaluations). The teaching commands note their own events (TeachingCommands::setNote).
// The events and their members are listed in docs/workstation.md ("Study logs").
#pragma once
#include <QObject>
#include <QString>
#include <QTimer>
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "core/study_log.h"
#include "core/trace.h"

class QUndoCommand;

namespace scaffold::ui {

class MainWindow;

// What a part of the window calls to note an event; empty (no log) notes nothing.
using StudyNote = core::StudyNote;

// A feedback item's members as the session file names them (first, last, credit, op,
// param), and its words as the window shows them (text).
core::StudyLog::Fields feedbackFields(const core::FeedbackItem& item);

// The window's wall clock for what it stamps (runs, feedback, the log): UTC, milliseconds.
std::string utcNow();

class StudyRecorder : public QObject {
  Q_OBJECT
 public:
  // Opens the log at `path` with the window's clocks; throws core::WriteError as StudyLog does.
  // `path` as the command line's bytes (a name need not be UTF-8).
  static std::unique_ptr<core::StudyLog> open(const std::string& path, const core::StudyLog::Fields& opened);
  StudyRecorder(std::unique_ptr<core::StudyLog> log, QObject* parent);
  ~StudyRecorder() override;  // notes log_closed and flushes the log to disk
  // Connects to the window's parts (after they are built).
  void watch(MainWindow& w);
  void note(const std::string& event, const core::StudyLog::Fields& fields = core::StudyLog::Fields::object());
  void sync();  // to disk; a failure stops the log, said as a failed write is
  const core::StudyLog& log() const { return *log_; }
  static std::string keyName(int qt_key);  // "Up", "Space", "Escape", "T", ...

 signals:
  void stopped(const QString& problem);  // once, when a write failed and the log stopped
  void moved(const QString& notice);     // the log's file was removed or replaced and it goes on elsewhere

 private:
  void noteSelection();
  void record(const std::string& event, const core::StudyLog::Fields& fields);
  long long stepNo(const QUndoCommand* c) const;  // 0: a step done before the log (none yet)
  std::unique_ptr<core::StudyLog> log_;
  MainWindow* w_ = nullptr;
  // A drag selects a new segment at every mouse move: the segment is noted once it has held
  // still this long, when something else is noted, or when it is cleared.
  QTimer settle_;
  static constexpr int kSettleMs = 400;
  std::pair<int, int> pending_{-1, -1}, noted_{-1, -1};  // the segment settling, and the one last noted
  int pending_run_ = -1, noted_run_ = -1;
  long long steps_ = 0;                               // step_done lines so far
  std::map<const QUndoCommand*, long long> step_no_;  // the stack's steps by their step_no
};

}  // namespace scaffold::ui
