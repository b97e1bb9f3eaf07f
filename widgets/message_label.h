#pragma once
// The status, warning and error lines of the pages and dialogs: one look
// everywhere (an error bold red, a warning amber), wrapped and selectable so
// that a message naming a file and its problem can be copied into a report.
#include <QLabel>
#include <QString>

namespace wb {

enum class MessageTone { Plain, Warning, Error };

QLabel* makeMessageLabel(const QString& objectName, QWidget* parent, MessageTone tone = MessageTone::Plain);

// Shows `text` in the tone's look; the label's "tone" property says which
// (0 plain, 1 warning, 2 error), for tests.
void setMessage(QLabel* label, const QString& text, MessageTone tone);

// Only the look, for a label whose text is set elsewhere.
void setMessageTone(QLabel* label, MessageTone tone);

}  // namespace wb
