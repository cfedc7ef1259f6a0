#pragma once
// The syntax tree of an EDL scenario: what the reader produces and the factory consumes.
// Every node keeps the place it came from (file, line, column), through includes and macros.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace aerie::edl {

// A place in a source file. file_id indexes SourceManager::files().
struct Location {
  std::uint32_t file_id = 0;
  std::uint32_t line = 0;    // 1-based; 0 means "no location"
  std::uint32_t column = 0;  // 1-based, in bytes
};

enum class NodeKind : std::uint8_t {
  Number,      // 14000, -3.5, 1e-3          (number, is_integer, text)
  String,      // "F-16A"                     (text: contents, escapes resolved)
  Identifier,  // blue, true, player1         (text)
  Form,        // ( Type slot: value ... )    (text: type name; slots; args)
  List,        // { a: x  y  ... }            (items)
  Vector,      // [ 1 2 3 ]                   (args: Number nodes)
};

struct Node;
using NodePtr = std::unique_ptr<Node>;

// `name: value` inside a form.
struct Slot {
  std::string name;
  Location name_location;
  NodePtr value;
};

// An element of a list, or a top-level item of a file, with its optional `label:`.
struct ListItem {
  std::string label;  // empty when unlabelled
  Location label_location;
  NodePtr value;
};

struct Node {
  NodeKind kind = NodeKind::Identifier;
  Location location;  // of the first token of the node
  std::string text;
  double number = 0.0;
  bool is_integer = false;
  std::vector<NodePtr> args;    // Form: positional arguments, e.g. 14000 in ( Feet 14000 )
  std::vector<Slot> slots;      // Form: named slots in source order
  std::vector<ListItem> items;  // List
};

// The whole parsed input. A scenario file is normally one form; included fragments may be a
// sequence of (labelled) items, e.g. `p01: ( Aircraft ... )`.
struct Document {
  std::vector<ListItem> items;
  // Every macro name the text read while it was preprocessed (expanded, or tested by #ifdef,
  // #ifndef, defined or #if), sorted; see Preprocessor::macros_read.
  std::vector<std::string> macros_read;
};

}  // namespace aerie::edl
