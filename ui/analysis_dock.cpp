#include "ui/analysis_dock.h"

#include <QScrollArea>

namespace scaffold::ui {

AnalysisDock::AnalysisDock(QWidget* view, const QString& title, const QString& object_name, QWidget* parent)
    : QDockWidget(title, parent) {
  setObjectName(object_name);
  auto* sc = new QScrollArea(this);
  sc->setWidgetResizable(true);
  sc->setFrameShape(QFrame::NoFrame);
  sc->setWidget(view);
  setWidget(sc);
}

}  // namespace scaffold::ui
