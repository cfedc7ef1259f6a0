#include "aerie/core/component.hpp"

#include <algorithm>

#include "aerie/core/factory.hpp"

namespace aerie::core {

Component::~Component() = default;

Component* Component::root() {
  Component* c = this;
  while (c->parent_ != nullptr) c = c->parent_;
  return c;
}

std::string_view Component::type_name() const {
  return type_ != nullptr ? std::string_view(type_->name) : std::string_view("(unregistered)");
}

Component* Component::adopt(std::unique_ptr<Component> child, std::string slot_name,
                            std::string label) {
  child->parent_ = this;
  child->slot_name_ = std::move(slot_name);
  child->label_ = std::move(label);
  children_.push_back(std::move(child));
  return children_.back().get();
}

void Component::set_origin(const TypeInfo* type, const edl::Location& location, std::string origin,
                           std::filesystem::path source_dir) {
  type_ = type;
  location_ = location;
  origin_ = std::move(origin);
  source_dir_ = std::move(source_dir);
}

void Component::validate(edl::Diagnostics& /*diags*/) const {}

bool Component::slot_given(std::string_view name) const {
  return std::find(slots_given_.begin(), slots_given_.end(), name) != slots_given_.end();
}

}  // namespace aerie::core
