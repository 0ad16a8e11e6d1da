#include "app/panels/messages_panel.h"

#include <QClipboard>
#include <QGuiApplication>
#include <QHBoxLayout>
#include <QMenu>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QVBoxLayout>

#include "app/common/file_chooser.h"
#include "core/io/file_util.h"

namespace kinesim {

namespace {
const char* getLevelColor(LogLevel level) {
  switch (level) {
    case LogLevel::Debug:
      return "#808080";
    case LogLevel::Info:
      return "";
    case LogLevel::Warn:
      return "#b06000";
    case LogLevel::Error:
      return "#c00000";
  }
  return "";
}
}  // namespace

QString formatLogEntry(const LogEntry& entry) {
  return entry.time.toString(QStringLiteral("HH:mm:ss.zzz")) + QStringLiteral(" [") +
         QLatin1String(getLogLevelName(entry.level)) + QStringLiteral("] ") + entry.text;
}

MessagesPanel::MessagesPanel(QWidget* parent, LogLevel minimum)
    : QWidget(parent),
      sink_(
          [this](LogLevel level, const std::string& message) {
            // Any thread: stamp it now, show it later on the GUI thread. One
            // queued flush serves a burst of messages.
            LogEntry e{level, QDateTime::currentDateTime(), QString::fromStdString(message)};
            std::lock_guard<std::mutex> lock(pendingMutex_);
            pending_.push_back(std::move(e));
            if (flushQueued_) return;
            flushQueued_ = true;
            QMetaObject::invokeMethod(
                this, [this] { flushPending(); }, Qt::QueuedConnection);
          },
          minimum) {
  setObjectName("messagesPanel");
  view_ = new QPlainTextEdit(this);
  view_->setObjectName("messagesText");
  view_->setReadOnly(true);
  view_->setMaximumBlockCount(kMaxMessages);
  view_->setLineWrapMode(QPlainTextEdit::NoWrap);
  view_->setContextMenuPolicy(Qt::CustomContextMenu);
  connect(view_, &QWidget::customContextMenuRequested, this, &MessagesPanel::showContextMenu);

  auto* clearButton = new QPushButton(tr("Clear"), this);
  clearButton->setObjectName("messagesClear");
  auto* copyButton = new QPushButton(tr("Copy"), this);
  copyButton->setObjectName("messagesCopy");
  auto* saveButton = new QPushButton(tr("Save..."), this);
  saveButton->setObjectName("messagesSave");
  connect(clearButton, &QPushButton::clicked, this, &MessagesPanel::clear);
  connect(copyButton, &QPushButton::clicked, this, &MessagesPanel::copyToClipboard);
  connect(saveButton, &QPushButton::clicked, this, &MessagesPanel::chooseFileAndSave);

  auto* buttons = new QHBoxLayout;
  buttons->addWidget(clearButton);
  buttons->addWidget(copyButton);
  buttons->addWidget(saveButton);
  buttons->addStretch();
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(2, 2, 2, 2);
  layout->addLayout(buttons);
  layout->addWidget(view_);
}

MessagesPanel::~MessagesPanel() = default;

void MessagesPanel::flushPending() {
  std::vector<LogEntry> batch;
  {
    std::lock_guard<std::mutex> lock(pendingMutex_);
    batch.swap(pending_);
    flushQueued_ = false;
  }
  for (LogEntry& e : batch) {
    appendToView(e);
    entries_.push_back(std::move(e));
    if (static_cast<int>(entries_.size()) > kMaxMessages) entries_.pop_front();
  }
  if (!batch.empty()) emit messagesAppended(static_cast<int>(batch.size()));
}

void MessagesPanel::appendToView(const LogEntry& entry) {
  QString html = formatLogEntry(entry).toHtmlEscaped();
  html.replace(QLatin1Char('\n'), QStringLiteral("<br>"));
  const char* color = getLevelColor(entry.level);
  if (*color)
    html = QStringLiteral("<span style=\"color:%1\">%2</span>").arg(QLatin1String(color), html);
  view_->appendHtml(html);
}

QString MessagesPanel::getText() const {
  QString out;
  for (const LogEntry& e : entries_) out += formatLogEntry(e) + QLatin1Char('\n');
  return out;
}

void MessagesPanel::clear() {
  entries_.clear();
  view_->clear();
}

void MessagesPanel::copyToClipboard() const {
  // A selection copies what is selected; otherwise everything.
  QString selected = view_->textCursor().selectedText();
  QGuiApplication::clipboard()->setText(
      selected.isEmpty() ? getText() : selected.replace(QChar::ParagraphSeparator, '\n'));
}

bool MessagesPanel::saveToFile(const QString& path, QString* error) const {
  try {
    writeFileAtomically(path.toStdString(), getText().toStdString());
  } catch (const std::exception& e) {
    if (error) *error = QString::fromStdString(e.what());
    return false;
  }
  return true;
}

void MessagesPanel::chooseFileAndSave() {
  const QString path = chooseSaveFile(this, tr("Save Messages"), "messages.log",
                                      tr("Log files (*.log *.txt);;All files (*)"));
  if (path.isEmpty()) return;
  QString error;
  if (!saveToFile(path, &error)) log::error("Could not save the messages: " + error.toStdString());
}

void MessagesPanel::showContextMenu(const QPoint& position) {
  QMenu* menu = view_->createStandardContextMenu(position);
  menu->addSeparator();
  menu->addAction(tr("Clear"), this, &MessagesPanel::clear);
  menu->addAction(tr("Copy All"), this,
                  [this] { QGuiApplication::clipboard()->setText(getText()); });
  menu->addAction(tr("Save..."), this, &MessagesPanel::chooseFileAndSave);
  menu->setAttribute(Qt::WA_DeleteOnClose);
  menu->popup(view_->viewport()->mapToGlobal(position));
}

}  // namespace kinesim
