#include "aerie/core/component.hpp"

#include <algorithm>

#include "aerie/core/factory.hpp"

namespace aerie::core {

Component::Component() : cold_(std::make_unique<Cold>()) {}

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
  child->cold_->slot_name = std::move(slot_name);
  child->cold_->label = std::move(label);
  cold_->children.push_back(std::move(child));
  return cold_->children.back().get();
}

void Component::set_origin(const TypeInfo* type, const edl::Location& location, std::string origin,
                           std::filesystem::path source_dir) {
  type_ = type;
  cold_->location = location;
  cold_->origin = std::move(origin);
  cold_->source_dir = std::move(source_dir);
}

void Component::validate(edl::Diagnostics& /*diags*/) const {}

bool Component::slot_given(std::string_view name) const {
  const auto& given = cold_->slots_given;
  return std::find(given.begin(), given.end(), name) != given.end();
}

}  // namespace aerie::core
