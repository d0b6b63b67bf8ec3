// Every keyboard shortcut of the workstation in one table. The window makes its menu actions
// from it and the F1 list is printed from it, so the two cannot disagree.
#pragma once
#include <QKeySequence>
#include <QList>
#include <QString>
#include <optional>
#include <vector>

namespace scaffold::ui {

enum class Command {
  New, Open, OpenExample, Save, SaveAs, ExportVideo, Quit,  // File
  Undo, Redo,                                               // Edit
  Demonstrate, DemonstrateHere, KeepDemo, DiscardDemo, Practice, PractiseLive, HalfSpeed, CoachKeys, PlayPause,  // Teach
  PlaybackStart, PlaybackEnd,
  SuggestFeedback, ToggleColouring, FollowRobot, FitView, ZoomIn, ZoomOut, SupportMap,
  ApplyFeedback,                                            // the feedback palette's button
  Shortcuts, UserGuide                                      // Help
};

struct Shortcut {
  std::optional<Command> command;  // none: keys handled by a view (teleoperation, mouse)
  const char* menu;                // "File", "Edit", "Teach", "Help"; nullptr: not in a menu
  const char* text;                // the action's text, with its & mnemonic
  QList<QKeySequence> keys;        // the first is the one menus show; empty for keys listed by `names`
  const char* names;               // how the F1 list names keys without a QKeySequence
  const char* help;                // what it does (the F1 list)
};

const std::vector<Shortcut>& shortcutTable();
const Shortcut& shortcutOf(Command c);
// The F1 list: one row per entry of the table, as rich text.
QString shortcutListHtml();

}  // namespace scaffold::ui
