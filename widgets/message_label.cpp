#include "widgets/message_label.h"

#include <QVariant>

namespace wb {

void setMessageTone(QLabel* label, MessageTone tone) {
  switch (tone) {
    case MessageTone::Plain:
      label->setStyleSheet(QString());
      break;
    case MessageTone::Warning:
      label->setStyleSheet(QStringLiteral("color: #b35c00"));
      break;
    case MessageTone::Error:
      label->setStyleSheet(QStringLiteral("color: #c0392b; font-weight: bold"));
      break;
  }
  label->setProperty("tone", int(tone));
}

QLabel* makeMessageLabel(const QString& objectName, QWidget* parent, MessageTone tone) {
  auto* label = new QLabel(parent);
  label->setObjectName(objectName);
  label->setWordWrap(true);
  label->setTextInteractionFlags(Qt::TextSelectableByMouse);
  setMessageTone(label, tone);
  return label;
}

void setMessage(QLabel* label, const QString& text, MessageTone tone) {
  setMessageTone(label, tone);
  label->setText(text);
}

}  // namespace wb
