// Help > User guide shows docs/user-guide.md in the window: its headings as text, its
// screenshots as images from its folder.
#include "ui/user_guide.h"

#include <QFile>
#include <QImage>
#include <QMenuBar>
#include <QRegularExpression>
#include <QScrollBar>
#include <QTextBlock>
#include <QTextBrowser>
#include <QTextImageFormat>

#include "ui_test.h"

using namespace scaffold;

class UserGuideTest : public QObject {
  Q_OBJECT
 private slots:
  void theGuideIsShownWithItsImages() {
    const QString file = ui::UserGuide::path();
    QVERIFY2(QFile::exists(file), qPrintable(file));
    ui::UserGuide guide(nullptr);
    const QString text = guide.browser()->toPlainText();
    QVERIFY2(text.contains("Practise live: taking over"), qPrintable(text.left(200)));
    QVERIFY(!text.contains("## "));  // rendered, not the Markdown source
    // Every image the guide names is loaded from beside it.
    QFile md(file);
    QVERIFY(md.open(QIODevice::ReadOnly));
    const QString source = QString::fromUtf8(md.readAll());
    static const QRegularExpression image("!\\[[^\\]]*\\]\\(([^)]+)\\)");
    int images = 0;
    for (auto it = image.globalMatch(source); it.hasNext(); ++images) {
      const QString name = it.next().captured(1);
      const QVariant r = guide.browser()->document()->resource(QTextDocument::ImageResource, QUrl(name));
      QVERIFY2(r.isValid() && !r.value<QImage>().isNull(), qPrintable(name));
    }
    QVERIFY(images >= 3);
    // Shown at 820 px, no screenshot is wider than the view: nothing scrolls sideways.
    guide.show();
    QVERIFY(QTest::qWaitForWindowExposed(&guide));
    QTRY_COMPARE(guide.browser()->horizontalScrollBar()->maximum(), 0);
    // And no narrower than they need: the window's screenshot fills most of the view's width.
    const QTextDocument* doc = guide.browser()->document();
    double widest = 0;
    for (QTextBlock b = doc->begin(); b.isValid(); b = b.next())
      for (auto f = b.begin(); !f.atEnd(); ++f)
        if (f.fragment().charFormat().isImageFormat()) widest = std::max(widest, f.fragment().charFormat().toImageFormat().width());
    QVERIFY2(widest > 0.8 * guide.browser()->viewport()->width(), qPrintable(QString::number(widest)));
  }

  void itIsInTheHelpMenu() {
    uitest::freshSettings();
    ui::MainWindow w(uitest::taught({"left"}), {});
    QAction* a = w.action(ui::Command::UserGuide);
    QVERIFY(a && a->text().remove('&') == "User guide");
    bool in_help = false;
    for (QAction* m : w.menuBar()->actions())
      if (m->text().remove('&') == "Help" && m->menu()) in_help = m->menu()->actions().contains(a);
    QVERIFY(in_help);
    // Triggered, the guide opens (a modal dialog), and closes.
    bool shown = false;
    uitest::answerDialog([&shown](QWidget* top) {
      auto* g = qobject_cast<ui::UserGuide*>(top);
      if (g) shown = !g->browser()->toPlainText().isEmpty(), g->reject();
      return g != nullptr;
    }, 2000);
    a->trigger();
    QVERIFY(shown);
  }
};

static uitest::Register<UserGuideTest> registered_user_guide("user_guide");
#include "user_guide_test.moc"
