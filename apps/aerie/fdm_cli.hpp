#pragma once
// Shared by `aerie fly` and `aerie trim`: loading an aircraft for a command, with the load
// report on stderr, and checking that what a command wrote got through.

#include <cerrno>
#include <cstring>
#include <iostream>
#include <memory>
#include <string>
#include <utility>

#include "aerie/fdm/aircraft.hpp"

namespace aerie::app {

inline std::shared_ptr<const fdm::AircraftModel> load_aircraft_for_cli(const std::string& path) {
  fdm::LoadReport report;
  auto model = fdm::AircraftModel::load(path, report);
  if (!report.diagnostics().empty()) std::cerr << report.format();
  if (!model) std::cerr << "aerie: cannot load aircraft " << path << "\n";
  return model;
}

// Watches an output stream for its first failed write and keeps the reason (errno right after
// it: later calls may change errno). A full disk fails a write only when the stream's buffer
// goes out, so call note() after each write and finish() once at the end.
class WriteCheck {
 public:
  WriteCheck(std::ostream& out, std::string name) : out_(out), name_(std::move(name)) {}
  void note() {
    if (!out_ && errno_ == 0) errno_ = errno != 0 ? errno : EIO;
  }
  // Flushes. True if every write got through; otherwise prints
  // "aerie <command>: <name>: cannot write: <reason>" and returns false.
  bool finish(const char* command) {
    out_.flush();
    note();
    if (errno_ == 0) return true;
    std::cerr << "aerie " << command << ": " << name_ << ": cannot write: " << std::strerror(errno_)
              << "\n";
    return false;
  }

 private:
  std::ostream& out_;
  std::string name_;
  int errno_ = 0;
};

}  // namespace aerie::app
