// Shared by the Tools-dialog tests and the tutorial tests: running a dialog
// as a person does (Run, then wait while the event loop runs), reading the
// Messages window, and running kinesim-cmd on the same settings.
#pragma once

#include <QProcess>
#include <QPushButton>
#include <QRegularExpression>
#include <QString>
#include <QStringList>
#include <cmath>
#include <string>

#include "app/dialogs/tool_dialog.h"
#include "app/panels/messages_panel.h"
#include "gui/gui_test_support.h"

namespace kinesim::test {

// Clicks Run and runs the event loop until the tool ended. False if it did
// not start or did not end in time.
inline bool clickRunAndWait(ToolDialog& dialog, int timeoutMs = 120000) {
  if (!dialog.getRunButton()->isEnabled()) return false;
  dialog.getRunButton()->click();
  if (!dialog.isRunning()) return false;
  return waitFor([&] { return !dialog.isRunning(); }, timeoutMs);
}

// The text of the last Messages line that starts with `prefix` ("" if none).
inline QString findLastMessage(const MessagesPanel& messages, const QString& prefix) {
  const auto& entries = messages.getEntries();
  for (auto it = entries.rbegin(); it != entries.rend(); ++it)
    if (it->text.startsWith(prefix)) return it->text;
  return QString();
}

// The number after "<name> = " in a message line (NaN if absent).
inline double readNumberAfter(const QString& line, const QString& name) {
  const QRegularExpression re(QRegularExpression::escape(name) + " = ([-+0-9.eE]+|nan|inf)");
  const QRegularExpressionMatch m = re.match(line);
  return m.hasMatch() ? m.captured(1).toDouble() : std::nan("");
}

// Runs `kinesim-cmd run-tool setup` and returns its standard output; fails
// the test if it does not exit with 0.
inline QString runCommandLineTool(const QString& setupPath) {
  QProcess cmd;
  cmd.setProcessChannelMode(QProcess::SeparateChannels);
  cmd.start(QStringLiteral(KINESIM_CMD_PATH), {"run-tool", setupPath});
  const bool ended = cmd.waitForFinished(300000);
  const QString out = QString::fromUtf8(cmd.readAllStandardOutput());
  EXPECT_TRUE(ended && cmd.exitStatus() == QProcess::NormalExit && cmd.exitCode() == 0)
      << "kinesim-cmd run-tool " << setupPath.toStdString() << " failed:\n"
      << out.toStdString() << QString::fromUtf8(cmd.readAllStandardError()).toStdString();
  return out;
}

// The line of the command's output that contains `text`, without the
// "[info] " level prefix ("" if none).
inline QString findOutputLine(const QString& output, const QString& text) {
  for (QString line : output.split('\n'))
    if (line.contains(text)) {
      const int close = line.indexOf("] ");
      return close >= 0 && line.startsWith('[') ? line.mid(close + 2) : line;
    }
  return QString();
}

}  // namespace kinesim::test
