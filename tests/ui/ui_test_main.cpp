// The workstation tests' main: `ui_tests` runs every registered test class, `ui_tests NAME
// [QtTest options]` one of them (ctest runs each as its own test under xvfb-run).
#include <QDir>
#include <QDockWidget>
#include <QTemporaryDir>
#include <cstring>
#include <iostream>

#include "ui_test.h"

namespace uitest {

std::map<std::string, Factory>& registry() {
  static std::map<std::string, Factory> r;
  return r;
}

std::string trackPath() { return std::string(SCAFFOLD_SOURCE_DIR) + "/resources/tracks/paper.json"; }

std::unique_ptr<scaffold::sim::Teaching> taught(const std::vector<std::string>& primitives) {
  using namespace scaffold;
  auto t = sim::Teaching::onTrack(trackPath());
  for (const std::string& r : primitives)
    for (int k = 0; k < 2; ++k) {
      const core::CourseId c = core::CourseId::region(r);
      sim::Demonstrator d(t->arena().track(), t->arena().course(c), static_cast<std::uint64_t>(k));
      t->demonstrate(c, 100 + static_cast<std::uint64_t>(k), d);
    }
  t->update();
  return t;
}

void freshSettings() {
  QStandardPaths::setTestModeEnabled(true);
  QSettings().clear();
  QFile::remove(scaffold::ui::MainWindow::recoveryPath());
}

void answerDialog(std::function<bool(QWidget*)> answer, int ms) {
  QTimer::singleShot(ms, [answer, ms] {
    for (QWidget* top : QApplication::topLevelWidgets())
      if (top->isVisible() && top->isModal() && answer(top)) return;
    answerDialog(answer, ms);  // not up yet
  });
}

void showAt(scaffold::ui::MainWindow& win, int w, int h) {
  win.resize(w, h);
  win.show();
  QVERIFY(QTest::qWaitForWindowExposed(&win));
  QTest::qWait(150);  // the first-start dock sizes are set once the window is laid out
  QApplication::processEvents();
}

void activate(scaffold::ui::MainWindow& w) {
  w.show();
  QVERIFY(QTest::qWaitForWindowExposed(&w));
  w.activateWindow();
  QVERIFY(QTest::qWaitForWindowActive(&w));
}

bool practiseOn(scaffold::ui::MainWindow& w, const scaffold::core::CourseId& c) {
  w.setCourse(c);
  w.practice();
  w.waitIdle();
  return QTest::qWaitFor([&w] { return !w.busy(); }, 5000);
}

void key(QWidget* w, int k, bool auto_repeat) {
  QKeyEvent press(QEvent::KeyPress, k, Qt::NoModifier, QString(), auto_repeat);
  QApplication::sendEvent(w, &press);
  QKeyEvent release(QEvent::KeyRelease, k, Qt::NoModifier, QString(), auto_repeat);
  QApplication::sendEvent(w, &release);
}

}  // namespace uitest

int main(int argc, char** argv) {
  // A home of this process's own: QSettings (the window's layout, recent files, last folder)
  // and the recovery file live under $HOME/.qttest in test mode, and ctest runs the classes
  // side by side; with one shared home, one class's window saved or cleared the layout another
  // class's test had just saved and was about to restore.
  QTemporaryDir home(QDir::tempPath() + "/scaffold-ui-tests-XXXXXX");
  if (!home.isValid()) {
    std::cerr << "cannot make a temporary home under " << QDir::tempPath().toStdString() << "\n";
    return 2;
  }
  qputenv("HOME", home.path().toLocal8Bit());
  QApplication app(argc, argv);
  QApplication::setApplicationName("scaffold-ui-tests");
  QApplication::setOrganizationName("Scaffold");
  uitest::freshSettings();
  std::string only;
  QStringList args{QString::fromLocal8Bit(argv[0])};
  for (int i = 1; i < argc; ++i) {
    if (i == 1 && argv[i][0] != '-') only = argv[i];
    else args << QString::fromLocal8Bit(argv[i]);
  }
  if (!only.empty() && !uitest::registry().count(only)) {
    std::cerr << "no test class " << only << "; there are:";
    for (const auto& [name, f] : uitest::registry()) std::cerr << " " << name;
    std::cerr << "\n";
    return 2;
  }
  int failed = 0;
  for (const auto& [name, make] : uitest::registry()) {
    if (!only.empty() && name != only) continue;
    uitest::freshSettings();
    const auto test = make();
    failed += QTest::qExec(test.get(), args) != 0;
  }
  return failed;
}
