#include "ui/shortcuts.h"

#include <QCoreApplication>
#include <stdexcept>

namespace scaffold::ui {

const std::vector<Shortcut>& shortcutTable() {
  using C = Command;
  static const std::vector<Shortcut> table = {
      {C::New, "File", "&New", QKeySequence::New, nullptr, "new session on the same track"},
      {C::Open, "File", "&Open...", QKeySequence::Open, nullptr, "open a session"},
      {C::Save, "File", "&Save", QKeySequence::Save, nullptr, "save the session"},
      {C::SaveAs, "File", "Save &As...", QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S), nullptr, "save the session under another name"},
      {C::ExportVideo, "File", "Export run as &video...", QKeySequence(Qt::CTRL | Qt::Key_E), nullptr, "write the shown run as a video"},
      {C::Quit, "File", "&Quit", QKeySequence(Qt::CTRL | Qt::Key_Q), nullptr, "quit"},
      {C::Undo, "Edit", "&Undo", QKeySequence::Undo, nullptr, "undo (demonstrations, feedback, practice runs, deletions)"},
      {C::Redo, "Edit", "&Redo", QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), nullptr, "redo"},
      {C::Demonstrate, "Teach", "&Demonstrate", QKeySequence(Qt::CTRL | Qt::Key_D), nullptr, "demonstrate on the chosen course"},
      {std::nullopt, nullptr, nullptr, {}, "Arrow Up / Down", "target speed ±0.1 m/s (while demonstrating)"},
      {std::nullopt, nullptr, nullptr, {}, "Arrow Left / Right", "target turn rate ±0.25 rad/s (while demonstrating)"},
      {std::nullopt, nullptr, nullptr, {}, "Space", "stop: targets to zero (while demonstrating)"},
      {std::nullopt, nullptr, nullptr, {}, "Esc", "end the demonstration"},
      {C::Practice, "Teach", "&Practice run", QKeySequence(Qt::CTRL | Qt::Key_P), nullptr, "practice run of the course's policy"},
      {C::PlayPause, "Teach", "Play / &pause", QKeySequence(Qt::Key_K), nullptr, "play / pause the shown run"},
      {C::ToggleColouring, "Teach", "Toggle &colouring", QKeySequence(Qt::CTRL | Qt::Key_L), nullptr,
       "colour the path by data support / by selected policy"},
      {C::FitView, "Teach", "&Fit view", QKeySequence(Qt::Key_F), nullptr, "fit the track in the view"},
      {C::SupportMap, "Teach", "Support &map", QKeySequence(Qt::CTRL | Qt::Key_M), nullptr,
       "colour the centreline by the scaffolded policy's data support"},
      {C::ApplyFeedback, nullptr, "Apply feedback", QKeySequence(Qt::Key_Return), nullptr,
       "apply the chosen feedback to the selected segment"},
      {std::nullopt, nullptr, nullptr, {}, "Mouse",
       "left drag on the path: select; click / shift-click / double-click: step / extend / colour stretch; right drag: "
       "pan; wheel: zoom"},
      {C::Shortcuts, "Help", "&Keyboard shortcuts", QKeySequence(Qt::Key_F1), nullptr, "this list"},
  };
  return table;
}

const Shortcut& shortcutOf(Command c) {
  for (const auto& s : shortcutTable())
    if (s.command == c) return s;
  throw std::logic_error("a command without a shortcut entry");
}

QString shortcutListHtml() {
  QString html = "<table cellspacing=\"0\" cellpadding=\"2\">";
  for (const auto& s : shortcutTable()) {
    const QString keys = s.keys ? QString::fromUtf8(s.keys) : s.key.toString(QKeySequence::NativeText);
    html += QString("<tr><td>%1</td><td width=\"12\"></td><td>%2</td></tr>")
                .arg(keys.toHtmlEscaped(), QCoreApplication::translate("Shortcuts", s.help).toHtmlEscaped());
  }
  return html + "</table>";
}

}  // namespace scaffold::ui
