#pragma once
// The errors that mean "the user's input is wrong" (exit code 2), as opposed to a bug.
//
//  - BadInput: a refusal with a message that stands alone (an unwritable output file, a bad
//    address on the command line).
//  - ScenarioError: a refusal that belongs to one component of the scenario (an aircraft
//    that cannot be found or trimmed, an agent without a UAV); it is reported at that
//    component's file:line:col. Thrown from set-up code (reset, expand), never from a frame.

#include <stdexcept>
#include <string>

namespace aerie::core {

class Component;

class BadInput : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ScenarioError : public BadInput {
 public:
  ScenarioError(const Component& where, const std::string& message)
      : BadInput(message), where_(&where) {}
  const Component& where() const { return *where_; }

 private:
  const Component* where_;
};

}  // namespace aerie::core
