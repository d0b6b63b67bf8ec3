// Help > User guide shows docs/user-guide.md in the window: its headings as text, its
// screenshots as images from its folder.
#include "ui/user_guide.h"

#include <QFile>
#include <QImage>
#include <QMenuBar>
#include <QPushButton>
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
    // A link to another document opens it in the guide; Back returns.
    auto* back = guide.findChild<QPushButton*>("GuideBack");
    QVERIFY(back && !back->isEnabled());
    guide.browser()->setSource(QUrl("workstation.md"), QTextDocument::MarkdownResource);
    QVERIFY(guide.browser()->toPlainText().contains("Take over here"));
    QVERIFY(back->isEnabled());
    back->click();
    QVERIFY(guide.browser()->toPlainText().contains("Practise live: taking over"));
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
    // Triggered, the guide opens beside the window, not modal: the window still takes keys and
    // clicks, so a person follows it while teaching. Triggered again, the same one comes up.
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    a->trigger();
    auto* guide = w.findChild<ui::UserGuide*>();
    QVERIFY(guide && guide->isVisible() && !guide->isModal());
    QVERIFY(!guide->browser()->toPlainText().isEmpty());
    QVERIFY(QApplication::activeModalWidget() == nullptr);
    a->trigger();
    QCOMPARE(w.findChildren<ui::UserGuide*>().size(), 1);
    guide->close();
    QTRY_VERIFY(w.findChildren<ui::UserGuide*>().isEmpty());
  }
};

static uitest::Register<UserGuideTest> registered_user_guide("user_guide");
#include "user_guide_test.moc"
