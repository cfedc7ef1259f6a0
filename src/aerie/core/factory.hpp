#pragma once
// The Factory: the registry of component types (the one allowed singleton) and the builder
// that turns a parsed scenario (edl::Document) into a tree of components.
//
// Registering a type is one statement in the type's own .cpp file:
//
//   const core::Registration<Player, Component> kPlayerType{"Player", "An entity that ..."};
//
// T's slots come from `static void T::declare_slots(SlotTable<T>&)` if T declares one; the
// slots of Base (and its bases) are inherited. Plugins register more types the same way from
// their static initialisers (see plugin.hpp).
//
// Building reports every problem of a file in one pass through edl::Diagnostics, each at its
// file:line:col: unknown type or slot (with "did you mean"), a value of the wrong type or unit,
// a value out of range, a missing required slot, and whatever the components' validate()
// finds (e.g. a duplicate player id). Once the Diagnostics reach their error limit the
// Builder stops (one note says where) and returns null. Messages quote the scenario's text
// cut to edl::kMaxQuotedBytes.

#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>
#include <typeindex>
#include <vector>

#include "aerie/core/component.hpp"
#include "aerie/core/slot.hpp"
#include "aerie/edl/source.hpp"
#include "aerie/edl/syntax.hpp"

namespace aerie::core {

struct TypeInfo {
  std::string name;
  std::string doc;
  std::type_index type = std::type_index(typeid(Component));
  std::optional<std::type_index> base;                 // nullopt: derives directly from Component
  std::function<std::unique_ptr<Component>()> create;  // empty for abstract types
  std::vector<SlotSpec> slots;                         // this type's own slots
  std::string library;  // where it was registered: empty for aerie itself, else the plugin
};

class Factory final {
 public:
  // The process-wide registry.
  static Factory& instance();

  // Adds a type; a second registration of the same name is ignored and returns false.
  // While a plugin loads (begin_plugin .. commit_plugin), registrations are held back.
  bool add(TypeInfo info);

  // Plugin loading (plugin.cpp): the types a library registers while it is opened are staged,
  // then committed once its API version is checked. commit_plugin refuses (and registers
  // nothing) when a staged name is already registered or registered twice, naming both
  // libraries; it returns the reason, or "" when the types were added.
  void begin_plugin(std::string library);
  std::string commit_plugin();
  void discard_plugin();

  const TypeInfo* find(std::string_view name) const;
  const TypeInfo* find(std::type_index type) const;
  // The registered base of `t` (null at the top of a hierarchy).
  const TypeInfo* base_of(const TypeInfo& t) const;
  // True if `t` is `base` or derives from it (a null base accepts any type).
  bool is_a(const TypeInfo& t, const TypeInfo* base) const;
  // The slot of `t` or of one of its bases, nearest first.
  const SlotSpec* find_slot(const TypeInfo& t, std::string_view slot) const;
  // Every slot of `t`, the most basic type's first.
  std::vector<const SlotSpec*> all_slots(const TypeInfo& t) const;
  // Registered types sorted by name.
  std::vector<const TypeInfo*> types() const;
  std::vector<std::string> type_names() const;

 private:
  Factory() = default;
  std::map<std::string, TypeInfo, std::less<>> by_name_;
  std::map<std::type_index, std::string> by_type_;
  bool staging_ = false;
  std::string staging_library_;
  std::vector<TypeInfo> staged_;
};

// Builds components from syntax trees, reporting problems to `diags`.
class Builder final {
 public:
  Builder(const Factory& factory, const edl::SourceManager& sources, edl::Diagnostics& diags)
      : factory_(factory), sources_(sources), diags_(diags) {}

  // Builds the form `node` as a component deriving from `base` (null: any). Returns null on
  // problems that leave no component to return; smaller problems are reported and skipped.
  std::unique_ptr<Component> build(const edl::Node& node, const TypeInfo* base);
  // Builds the one top-level form of a document as a component deriving from `base`.
  std::unique_ptr<Component> build_document(const edl::Document& doc, const TypeInfo* base);

  // "file:line:col" of a location plus its include chain: "(included from file:line)".
  std::string describe(const edl::Location& loc) const;
  // The folder of the file `loc` is in (empty for text that came from no file).
  std::filesystem::path source_dir(const edl::Location& loc) const;

  // For components that build slots themselves (Component::build_slot).
  const Factory& factory() const { return factory_; }
  const edl::SourceManager& sources() const { return sources_; }
  edl::Diagnostics& diagnostics() const { return diags_; }

 private:
  bool convert(const SlotSpec& spec, const edl::Node& value, std::string_view owner,
               SlotValue& out);
  bool convert_real(const SlotSpec& spec, const edl::Node& value, double& out);
  bool check_range(const SlotSpec& spec, const edl::Node& value, double si);
  std::string base_name(const SlotSpec& spec) const;
  // True once `diags_` holds as many errors as it reports; the first time, notes where.
  bool stop_at_error_limit(const edl::Location& where);

  const Factory& factory_;
  const edl::SourceManager& sources_;
  edl::Diagnostics& diags_;
  bool stopped_ = false;
};

namespace detail {
template <class T>
concept DeclaresSlots = requires(SlotTable<T>& t) {
  T::declare_slots(t);
};
}  // namespace detail

// Registers T (deriving from Base) under `name`. See the file comment.
template <class T, class Base>
struct Registration {
  Registration(std::string name, std::string doc) {
    static_assert(std::is_base_of_v<Component, T>, "registered types derive from Component");
    static_assert(std::is_base_of_v<Base, T>, "Base must be a base of T");
    static_assert(std::is_final_v<T> || std::has_virtual_destructor_v<T>);
    TypeInfo info;
    info.name = std::move(name);
    info.doc = std::move(doc);
    info.type = std::type_index(typeid(T));
    if constexpr (!std::is_same_v<Base, Component> && !std::is_same_v<Base, T>) {
      info.base = std::type_index(typeid(Base));
    }
    if constexpr (!std::is_abstract_v<T>) {
      info.create = [] { return std::unique_ptr<Component>(std::make_unique<T>()); };
    }
    if constexpr (detail::DeclaresSlots<T>) {
      SlotTable<T> table(info.slots);
      T::declare_slots(table);
    }
    Factory::instance().add(std::move(info));
  }
};

}  // namespace aerie::core
