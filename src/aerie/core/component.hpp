#pragma once
// Component: a node of the simulation tree (Station > Simulation > Player > System), as built
// by the Factory from a scenario file.
//
// A component owns its children (the components given in its slots), knows its parent, the
// label it had in its list (`p1:` in `players: { p1: ( Player ... ) }`), the slot that holds
// it, its registered type and the place in the scenario it came from. Slots themselves are
// plain typed members of the derived class, set through the type's slot table (slot.hpp), so
// the running simulation never looks anything up by name.
//
// The tree and origin members are kept in a separate block behind a pointer: the frame loop
// never reads them, and inline they put about 190 bytes between the vptr and every derived
// class's hot members (a UAV has four or five components), in lines each frame fetches.

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "aerie/edl/syntax.hpp"

namespace aerie::edl {
class Diagnostics;
}

namespace aerie::core {

struct TypeInfo;
class Builder;

class Component {
 public:
  Component();
  Component(const Component&) = delete;
  Component& operator=(const Component&) = delete;
  Component(Component&&) = delete;
  Component& operator=(Component&&) = delete;
  virtual ~Component();

  Component* parent() const { return parent_; }
  // The root of the tree this component belongs to (itself when it has no parent).
  Component* root();
  const std::vector<std::unique_ptr<Component>>& children() const { return cold_->children; }

  // Registered type (null for components created directly in code, e.g. in tests).
  const TypeInfo* type() const { return type_; }
  // Registered type name, or "(unregistered)".
  std::string_view type_name() const;
  const std::string& label() const { return cold_->label; }
  const std::string& slot_name() const { return cold_->slot_name; }
  // Where the component's form starts in the scenario (line 0 when built in code), and the
  // same formatted as "file:line:col" with its include chain, for messages and `aerie dump`.
  const edl::Location& location() const { return cold_->location; }
  const std::string& origin() const { return cold_->origin; }

  // Takes ownership of `child`, recording the slot and label it was given under; returns it.
  Component* adopt(std::unique_ptr<Component> child, std::string slot_name, std::string label = {});

  // The folder of the scenario file this component's form is in (empty when built in code
  // or read from a string): where its relative file names (an aircraft) are resolved.
  const std::filesystem::path& source_dir() const { return cold_->source_dir; }

  // Called by the Factory when the type and origin are known (or by code building a tree).
  void set_origin(const TypeInfo* type, const edl::Location& location, std::string origin,
                  std::filesystem::path source_dir = {});
  // Names of the slots the scenario gave explicitly (the rest kept their defaults).
  const std::vector<std::string>& slots_given() const { return cold_->slots_given; }
  bool slot_given(std::string_view name) const;
  void note_slot_given(std::string name) { cold_->slots_given.push_back(std::move(name)); }

  // Checks that need the whole component (a required choice between slots, unique ids among
  // children); the Factory calls it once all slots are set. Problems go to `diags` at the
  // location of the component (or child) they concern. The default accepts everything.
  virtual void validate(edl::Diagnostics& diags) const;

  // Lets a type build one of its slots from the syntax itself (e.g. a generator that builds
  // many players from one template form). Called by the Builder for every slot of the form
  // before the usual conversion; return true when the slot was handled. The default: false.
  virtual bool build_slot(const edl::Node& /*form*/, const edl::Slot& /*slot*/,
                          Builder& /*builder*/) {
    return false;
  }

 private:
  // What only set-up, messages and tools read (see the file comment).
  struct Cold {
    std::vector<std::unique_ptr<Component>> children;
    std::string label;
    std::string slot_name;
    edl::Location location{};
    std::string origin;
    std::filesystem::path source_dir;
    std::vector<std::string> slots_given;
  };

  Component* parent_ = nullptr;
  const TypeInfo* type_ = nullptr;
  std::unique_ptr<Cold> cold_;  // never null
};

// Walks up from `c` to the first ancestor (or `c` itself) of type T; null when there is none.
// For set-up code only (it uses dynamic_cast); the frame loop uses cached pointers.
template <class T>
T* find_ancestor(Component* c) {
  for (; c != nullptr; c = c->parent()) {
    if (auto* t = dynamic_cast<T*>(c)) return t;
  }
  return nullptr;
}

}  // namespace aerie::core
