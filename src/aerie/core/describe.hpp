#pragma once
// Human-readable views of the tree and of the registry: the resolved tree that `aerie dump`
// prints, and the markdown reference of every type and slot that `aerie doc types` prints
// (committed as docs/reference/types.md, so the docs cannot drift from the code).

#include <string>

#include "aerie/core/component.hpp"
#include "aerie/core/factory.hpp"

namespace aerie::core {

// Each component: `label: Type  [file:line:col (included from ...)]`, then every slot with
// its value in SI units (slots left at their default marked so), then its children.
std::string dump_tree(const Component& root, const Factory& factory);

// Markdown of every registered type: its base, doc and slots (kind, unit, default, range,
// description), and the unit forms.
std::string types_markdown(const Factory& factory);

}  // namespace aerie::core
