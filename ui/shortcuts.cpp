#include "ui/shortcuts.h"

#include <QCoreApplication>
#include <QStringList>
#include <stdexcept>

namespace scaffold::ui {

const std::vector<Shortcut>& shortcutTable() {
  using C = Command;
  using K = QKeySequence;
  static const std::vector<Shortcut> table = {
      {C::New, "File", "&New", {K::New}, nullptr, "new session on the same track"},
      {C::Open, "File", "&Open...", {K::Open}, nullptr, "open a session"},
      {C::OpenExample, "File", "Open &example", {}, nullptr, "open the example session (a copy: Save asks where)"},
      {C::Save, "File", "&Save", {K::Save}, nullptr, "save the session"},
      {C::SaveAs, "File", "Save &As...", {K(Qt::CTRL | Qt::SHIFT | Qt::Key_S)}, nullptr, "save the session under another name"},
      {C::ExportVideo, "File", "Export run as &video...", {K(Qt::CTRL | Qt::Key_E)}, nullptr, "write the shown run as a video"},
      {C::Quit, "File", "&Quit", {K(Qt::CTRL | Qt::Key_Q)}, nullptr, "quit"},
      {C::Undo, "Edit", "&Undo", {K::Undo}, nullptr, "undo (demonstrations, feedback, practice runs, live practice runs with their take-overs, deletions)"},
      {C::Redo, "Edit", "&Redo", {K(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), K(Qt::CTRL | Qt::Key_Y)}, nullptr, "redo"},
      {C::Demonstrate, "Teach", "&Demonstrate", {K(Qt::CTRL | Qt::Key_D)}, nullptr,
       "demonstrate on the chosen course (it starts with your first arrow key)"},
      {std::nullopt, nullptr, nullptr, {}, "Arrow Up / Down", "target speed ±0.1 m/s per press (while demonstrating or after taking over)"},
      {std::nullopt, nullptr, nullptr, {}, "Arrow Left / Right", "target turn rate ±0.25 rad/s per press (while demonstrating or after taking over)"},
      {std::nullopt, nullptr, nullptr, {}, "Space", "pause: freeze the robot where it is, until Space again or an arrow key (while demonstrating)"},
      {std::nullopt, nullptr, nullptr, {}, "Esc", "end the demonstration or the live practice run"},
      {C::DemonstrateHere, "Teach", "Take over &here", {K(Qt::CTRL | Qt::Key_H)}, nullptr,
       "take over at the selected segment's start (the robot's pose, speed and command there) and demonstrate "
       "that stretch"},
      {C::KeepDemo, "Teach", "&Keep demonstration", {K(Qt::CTRL | Qt::Key_K)}, nullptr, "keep the demonstration that ended"},
      {C::DiscardDemo, "Teach", "D&iscard demonstration", {K(Qt::CTRL | Qt::Key_Delete)}, nullptr,
       "discard the demonstration that ended"},
      {C::Practice, "Teach", "&Practice run", {K(Qt::CTRL | Qt::Key_P)}, nullptr, "practice run of the course's policy"},
      {C::PractiseLive, "Teach", "Practise &live", {K(Qt::CTRL | Qt::Key_L)}, nullptr,
       "live practice run of the course's policy, in real time: you may take over"},
      {C::HalfSpeed, "Teach", "&Half-speed driving", {}, nullptr,
       "demonstrations, take-overs and live practice runs at half speed: twice the time to react"},
      {C::CoachKeys, "Teach", "&Correct with arrow keys", {}, nullptr,
       "in a live practice run, while the policy drives, an arrow key corrects it (COACH): ↑/↓ faster/slower "
       "(v ±0.2 m/s), ←/→ more left/right (ω ±0.25 rad/s), on the step shown 0.2 s before the key (in a pause, "
       "the step shown); T still takes over"},
      {std::nullopt, nullptr, nullptr, {}, "T",
       "take over the live practice run (the arrow keys then drive on from the robot's speed); T again hands back"},
      {C::PlayPause, "Teach", "Play / &pause", {K(Qt::Key_K)}, nullptr, "play / pause the shown run"},
      {C::PlaybackStart, "Teach", "Playback to s&tart", {K(Qt::Key_Home)}, nullptr, "the shown run's first step (in the focused Run history: its first run)"},
      {C::PlaybackEnd, "Teach", "Playback to &end", {K(Qt::Key_End)}, nullptr, "the shown run's last step, its whole path (in the focused Run history: its last run)"},
      {std::nullopt, nullptr, nullptr, {}, "Arrow Left / Right on the playback slider",
       "one step back / forward through the shown run (click the slider first; in the world view the arrows drive)"},
      {C::SuggestFeedback, "Teach", "&Suggest feedback", {K(Qt::CTRL | Qt::Key_T)}, nullptr,
       "the scripted teacher's suggestions for the latest practice run"},
      {C::ApplyFeedback, nullptr, "Apply", {K(Qt::Key_Return)}, nullptr, "apply the chosen feedback to the selected segment"},
      {C::ToggleColouring, "View", "Toggle &colouring", {K(Qt::Key_C)}, nullptr,
       "colour the path by data support / by selected policy"},
      {C::FollowRobot, "View", "F&ollow robot", {K(Qt::CTRL | Qt::Key_F)}, nullptr,
       "follow the robot while demonstrating and playing back"},
      {C::FitView, "View", "&Fit view", {K(Qt::Key_F)}, nullptr, "fit the track in the view"},
      {C::ZoomIn, "View", "Zoom &in", {K(Qt::Key_Plus), K(Qt::Key_Equal), K(Qt::CTRL | Qt::Key_Plus)}, nullptr,
       "zoom in on the view's centre (or the wheel, on the point under the mouse)"},
      {C::ZoomOut, "View", "Zoom o&ut", {K(Qt::Key_Minus), K(Qt::CTRL | Qt::Key_Minus)}, nullptr, "zoom out"},
      {C::SupportMap, "View", "Support &map", {K(Qt::CTRL | Qt::Key_M)}, nullptr,
       "colour the centreline by the scaffolded policy's data support"},
      {std::nullopt, nullptr, nullptr, {}, "Mouse",
       "left drag on the path: select; click / shift-click / double-click: step / extend / colour stretch; right or "
       "middle drag: pan; wheel: zoom"},
      {C::Shortcuts, "Help", "&Keyboard shortcuts", {K(Qt::Key_F1)}, nullptr, "this list"},
      {C::UserGuide, "Help", "&User guide", {}, nullptr, "the user guide, in the window"},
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
    QStringList keys;
    for (const QKeySequence& k : s.keys) keys << k.toString(QKeySequence::NativeText);
    if (s.names) keys << QString::fromUtf8(s.names);
    if (keys.isEmpty()) continue;  // a menu entry without a key
    html += QString("<tr><td>%1</td><td width=\"12\"></td><td>%2</td></tr>")
                .arg(keys.join(QCoreApplication::translate("Shortcuts", " or ")).toHtmlEscaped(),
                     QCoreApplication::translate("Shortcuts", s.help).toHtmlEscaped());
  }
  return html + "</table>";
}

}  // namespace scaffold::ui
