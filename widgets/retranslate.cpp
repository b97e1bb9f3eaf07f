#include "widgets/retranslate.h"

#include <QAbstractButton>
#include <QComboBox>
#include <QCoreApplication>
#include <QGroupBox>
#include <QHash>
#include <QLabel>
#include <QLineEdit>
#include <QMutex>
#include <QMutexLocker>
#include <QTabWidget>
#include <QTableWidget>
#include <QTranslator>
#include <memory>

namespace wb {

namespace {

struct Source {
  QByteArray context, text, disambiguation;
  int n = -1;
};

class TextRecorder : public QTranslator {
 public:
  void setInner(QTranslator* inner) {
    QMutexLocker lock(&mutex_);
    inner_.reset(inner);
  }

  bool isEmpty() const override { return false; }

  QString translate(const char* context, const char* sourceText, const char* disambiguation = nullptr,
                    int n = -1) const override {
    if (!sourceText || !*sourceText) return QString();
    QMutexLocker lock(&mutex_);
    const QString result = inner_ ? inner_->translate(context, sourceText, disambiguation, n) : QString();
    const QString shown = result.isNull() ? QString::fromUtf8(sourceText) : result;
    if (!sources_.contains(shown))
      sources_.insert(shown, Source{QByteArray(context ? context : ""), QByteArray(sourceText),
                                    QByteArray(disambiguation ? disambiguation : ""), n});
    return result;
  }

  bool find(const QString& text, Source& out) const {
    QMutexLocker lock(&mutex_);
    const auto it = sources_.constFind(text);
    if (it == sources_.constEnd()) return false;
    out = *it;
    return true;
  }

 private:
  mutable QMutex mutex_;
  std::unique_ptr<QTranslator> inner_;
  mutable QHash<QString, Source> sources_;
};

TextRecorder* recorder() {
  static TextRecorder* r = [] {
    auto* t = new TextRecorder;
    t->setParent(qApp);
    QCoreApplication::installTranslator(t);
    return t;
  }();
  return r;
}

// Installed as soon as the application exists, so that the texts of every
// widget made before the first language switch are known.
void installRecorder() { recorder(); }
Q_COREAPP_STARTUP_FUNCTION(installRecorder)

}  // namespace

void setLanguageTranslator(QTranslator* translator) {
  if (translator) translator->setParent(nullptr);
  recorder()->setInner(translator);
}

QString retranslated(const QString& text, bool* found) {
  Source s;
  const bool known = !text.isEmpty() && recorder()->find(text, s);
  if (found) *found = known;
  if (!known) return text;
  return QCoreApplication::translate(s.context.constData(), s.text.constData(),
                                     s.disambiguation.isEmpty() ? nullptr : s.disambiguation.constData(), s.n);
}

void retranslateTexts(QWidget* root) {
  if (!root) return;
  QList<QWidget*> widgets = root->findChildren<QWidget*>();
  widgets.prepend(root);
  for (QWidget* w : widgets) {
    if (w->isWindow()) w->setWindowTitle(retranslated(w->windowTitle()));
    if (!w->toolTip().isEmpty()) w->setToolTip(retranslated(w->toolTip()));
    if (auto* label = qobject_cast<QLabel*>(w))
      label->setText(retranslated(label->text()));
    else if (auto* button = qobject_cast<QAbstractButton*>(w))
      button->setText(retranslated(button->text()));
    else if (auto* box = qobject_cast<QGroupBox*>(w))
      box->setTitle(retranslated(box->title()));
    else if (auto* edit = qobject_cast<QLineEdit*>(w))
      edit->setPlaceholderText(retranslated(edit->placeholderText()));
    else if (auto* combo = qobject_cast<QComboBox*>(w))
      for (int i = 0; i < combo->count(); ++i) combo->setItemText(i, retranslated(combo->itemText(i)));
    if (auto* tabs = qobject_cast<QTabWidget*>(w))
      for (int i = 0; i < tabs->count(); ++i) tabs->setTabText(i, retranslated(tabs->tabText(i)));
    if (auto* table = qobject_cast<QTableWidget*>(w))
      for (int i = 0; i < table->columnCount(); ++i)
        if (QTableWidgetItem* item = table->horizontalHeaderItem(i)) item->setText(retranslated(item->text()));
  }
}

}  // namespace wb
