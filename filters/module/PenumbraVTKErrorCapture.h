#pragma once
// Private to the module: captures the ErrorEvent/WarningEvent output of VTK
// objects (readers, writers, their executives) so that VTK prints nothing and
// the caller reports a one-line reason its own way.

#include <string>
#include <utility>
#include <vector>

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkObject.h"
#include "vtkWeakPointer.h"

namespace penumbra {
namespace detail {

class VTKErrorCapture {
 public:
  VTKErrorCapture() {
    callback_->SetClientData(this);
    callback_->SetCallback(&VTKErrorCapture::onEvent);
  }
  ~VTKErrorCapture() {
    for (auto& [object, tag] : observed_)
      if (object) object->RemoveObserver(tag);
  }
  VTKErrorCapture(const VTKErrorCapture&) = delete;
  VTKErrorCapture& operator=(const VTKErrorCapture&) = delete;

  /// Captures the errors and warnings of `object` (and keeps them off stderr).
  void watch(vtkObject* object) {
    if (!object) return;
    observed_.emplace_back(object, object->AddObserver(vtkCommand::ErrorEvent, callback_));
    observed_.emplace_back(object, object->AddObserver(vtkCommand::WarningEvent, callback_));
  }

  /// The command itself, for APIs that take an error observer
  /// (vtkXMLReader::SetParserErrorObserver). Keep `this` alive while in use.
  vtkCommand* command() const { return callback_; }

  bool hasError() const { return !errors_.empty(); }
  const std::vector<std::string>& errors() const { return errors_; }
  const std::vector<std::string>& warnings() const { return warnings_; }

  /// The most telling message: the first error not merely saying that an
  /// algorithm "returned failure" (the executive's echo of the real error),
  /// else the first warning (some readers warn, then fail), else a generic
  /// line when there was an error at all.
  std::string reason() const {
    for (const std::string& e : errors_)
      if (e.find("returned failure for request") == std::string::npos) return e;
    if (!warnings_.empty()) return warnings_.front();
    return errors_.empty() ? std::string() : std::string("the VTK reader failed");
  }

  void clear() {
    errors_.clear();
    warnings_.clear();
  }

  /// "ERROR: In file.cxx, line 12\nvtkFoo (0x1234): text\n\n" -> "text".
  static std::string messageText(const char* raw) {
    std::string s = raw ? raw : "";
    if (s.rfind("ERROR: In ", 0) == 0 || s.rfind("Warning: In ", 0) == 0 ||
        s.rfind("Generic Warning: In ", 0) == 0) {
      const auto nl = s.find('\n');
      s = nl == std::string::npos ? std::string() : s.substr(nl + 1);
    }
    const auto firstLineEnd = s.find('\n');
    const auto tag = s.find("): ");
    if (tag != std::string::npos && tag < firstLineEnd) s = s.substr(tag + 3);
    // One line: newlines become "; ", surrounding blanks go.
    std::string line;
    bool pendingBreak = false;
    for (char c : s) {
      if (c == '\n' || c == '\r') {
        pendingBreak = !line.empty();
        continue;
      }
      if (pendingBreak) {
        line += "; ";
        pendingBreak = false;
      }
      line += c;
    }
    while (!line.empty() && (line.back() == ' ' || line.back() == '\t')) line.pop_back();
    return line;
  }

 private:
  static void onEvent(vtkObject*, unsigned long eventId, void* clientData, void* callData) {
    auto* self = static_cast<VTKErrorCapture*>(clientData);
    std::string text = messageText(static_cast<const char*>(callData));
    if (eventId == vtkCommand::ErrorEvent)
      self->errors_.push_back(std::move(text));
    else
      self->warnings_.push_back(std::move(text));
  }

  vtkNew<vtkCallbackCommand> callback_;
  std::vector<std::pair<vtkWeakPointer<vtkObject>, unsigned long>> observed_;
  std::vector<std::string> errors_;
  std::vector<std::string> warnings_;
};

}  // namespace detail
}  // namespace penumbra
