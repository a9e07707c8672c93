#pragma once
// Errors in user input. The CLI prints them as `FILE:LINE:COL: error: MESSAGE` and exits with 2.

#include <stdexcept>
#include <string>

#include "symdyn/model.hpp"

namespace symdyn {

class InputError : public std::runtime_error {
 public:
  InputError(SourceLoc loc, const std::string& message)
      : std::runtime_error(message), loc_(std::move(loc)) {}
  const SourceLoc& loc() const { return loc_; }
  // `FILE:LINE:COL: error: MESSAGE`, dropping the parts of the location that are unknown.
  std::string formatted() const {
    std::string out = loc_.file.empty() ? std::string("symdyn") : loc_.file;
    if (loc_.line > 0) {
      out += ":" + std::to_string(loc_.line);
      if (loc_.col > 0) out += ":" + std::to_string(loc_.col);
    }
    // One line always: control characters from quoted input are escaped, and a very long
    // message (a whole file quoted by mistake) is cut.
    std::string msg;
    for (char ch : std::string(what())) {
      if (ch == '\n') msg += "\\n";
      else if (ch == '\t') msg += "\\t";
      else if (ch == '\r') msg += "\\r";
      else msg += ch;
    }
    if (msg.size() > 400) msg = msg.substr(0, 397) + "...";
    return out + ": error: " + msg;
  }

 private:
  SourceLoc loc_;
};

// The one line of an internal error (exit 1): every bad input is an InputError, so anything
// else is a bug in symdyn. It names the stage and the model, and says how to report it.
inline std::string internal_error_message(const std::string& stage, const std::string& model,
                                          const std::string& what) {
  return "symdyn: internal error while " + stage + (model.empty() ? "" : " of " + model) + ": " +
         what + "; this is a bug in symdyn: please report it with the model file and this message";
}

}  // namespace symdyn
