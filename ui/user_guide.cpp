#include "ui/user_guide.h"

#include <QDialogButtonBox>
#include <QPushButton>
#include <QFileInfo>
#include <QScreen>
#include <QTextBlock>
#include <QTimer>
#include <QTextBrowser>
#include <QTextCursor>
#include <QTextDocumentFragment>
#include <QTextImageFormat>
#include <QTextList>
#include <cmath>
#include <QImage>
#include <QUrl>
#include <QVBoxLayout>
#include <algorithm>

#include "sim/resources.h"

namespace scaffold::ui {

QString UserGuide::path() { return QString::fromStdString(sim::findResource("docs/user-guide.md")); }

UserGuide::UserGuide(QWidget* parent) : QDialog(parent) {
  setObjectName("UserGuide");
  setWindowTitle(tr("User guide"));
  auto* l = new QVBoxLayout(this);
  text_ = new QTextBrowser(this);
  text_->setOpenExternalLinks(true);
  // Long paths and commands break anywhere rather than make the page scroll sideways.
  text_->setWordWrapMode(QTextOption::WrapAtWordBoundaryOrAnywhere);
  const QString file = path();
  if (file.isEmpty()) {
    text_->setPlainText(tr("The user guide (docs/user-guide.md) is not beside this program nor in its source tree. "
                           "It is in the project's repository, under docs/."));
  } else {
    // Relative images (user-guide/*.png) and links (workstation.md) resolve from its folder.
    text_->setSearchPaths({QFileInfo(file).absolutePath()});
    text_->setSource(QUrl::fromLocalFile(file), QTextDocument::MarkdownResource);
  }
  auto* ok = new QDialogButtonBox(QDialogButtonBox::Close, this);
  connect(ok, &QDialogButtonBox::rejected, this, &QDialog::reject);
  // Back from a linked document (workstation.md) to the guide.
  QPushButton* back = ok->addButton(tr("Back"), QDialogButtonBox::ActionRole);
  back->setObjectName("GuideBack");
  back->setEnabled(false);
  connect(text_, &QTextBrowser::backwardAvailable, back, &QPushButton::setEnabled);
  connect(back, &QPushButton::clicked, text_, &QTextBrowser::backward);
  connect(text_, &QTextBrowser::sourceChanged, this, [this] { QTimer::singleShot(0, this, [this] { fitImages(); }); });
  l->addWidget(text_);
  l->addWidget(ok);
  const QRect screen = parent && parent->screen() ? parent->screen()->availableGeometry() : QRect(0, 0, 900, 600);
  resize(std::min(820, screen.width() - 40), std::min(720, screen.height() - 60));
}

void UserGuide::resizeEvent(QResizeEvent* e) {
  QDialog::resizeEvent(e);
  QTimer::singleShot(0, this, [this] { fitImages(); });  // once the view has its new width
}

void UserGuide::fitImages() {
  QTextDocument* doc = text_->document();
  const double room = std::max(100.0, text_->viewport()->width() - 2 * doc->documentMargin() - 8);
  for (QTextBlock b = doc->begin(); b.isValid(); b = b.next()) {
    // A picture in a list item or an indented block has that much less room.
    const QTextBlockFormat bf = b.blockFormat();
    const int indent = bf.indent() + (b.textList() ? b.textList()->format().indent() : 0);
    const double here = std::max(50.0, room - bf.leftMargin() - bf.rightMargin() - indent * doc->indentWidth());
    for (auto it = b.begin(); !it.atEnd(); ++it) {
      const QTextFragment f = it.fragment();
      if (!f.isValid() || !f.charFormat().isImageFormat()) continue;
      QTextImageFormat img = f.charFormat().toImageFormat();
      const QImage picture = doc->resource(QTextDocument::ImageResource, QUrl(img.name())).value<QImage>();
      if (picture.isNull()) continue;
      const double w = std::min<double>(picture.width(), here);
      if (std::abs(img.width() - w) < 0.5) continue;
      img.setWidth(w);
      img.setHeight(w * picture.height() / picture.width());
      QTextCursor c(doc);
      c.setPosition(f.position());
      c.setPosition(f.position() + f.length(), QTextCursor::KeepAnchor);
      c.setCharFormat(img);
    }
  }
}

}  // namespace scaffold::ui
