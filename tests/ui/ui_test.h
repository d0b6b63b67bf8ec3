// Shared pieces of the workstation tests (QtTest under xvfb-run): the registry that lets one
// binary hold every test class (`ui_tests NAME` runs one), sessions to test on, and helpers
// that answer dialogs and measure widgets.
#pragma once
#include <QApplication>
#include <QMessageBox>
#include <QSettings>
#include <QStandardPaths>
#include <QTest>
#include <QTimer>
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "sim/demonstrator.h"
#include "sim/teaching.h"
#include "ui/main_window.h"

namespace uitest {

using Factory = std::function<std::unique_ptr<QObject>()>;
std::map<std::string, Factory>& registry();
template <class T>
struct Register {
  explicit Register(const char* name) {
    registry()[name] = [] { return std::unique_ptr<QObject>(new T); };
  }
};

std::string trackPath();
// A teaching state with two scripted demonstrations of each primitive (`primitives`: which).
std::unique_ptr<scaffold::sim::Teaching> taught(const std::vector<std::string>& primitives = {"left", "straight", "right"});
// A fresh start: test-mode paths, no saved window layout, no recovery file.
void freshSettings();
// Answers the next modal dialog of type T (a message box, a dialog) by `answer` within `ms`.
void answerDialog(std::function<bool(QWidget*)> answer, int ms = 200);
// A window shown at w x h (the default layout), laid out.
void showAt(scaffold::ui::MainWindow& win, int w, int h);
// Shows the window and waits until it is exposed and active (keys reach it).
void activate(scaffold::ui::MainWindow& w);
// A practice run on course c, waited for (its policies re-derived): true once the window is idle.
bool practiseOn(scaffold::ui::MainWindow& w, const scaffold::core::CourseId& c);
// Sends a key press (auto_repeat: as a held key's repeat) and its release to `w`.
void key(QWidget* w, int qt_key, bool auto_repeat = false);

}  // namespace uitest
