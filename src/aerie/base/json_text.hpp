#pragma once
// The text of a JSON value, as every JSON file aerie writes is made (statistics, run summary,
// sweep). Strings in aerie are bytes: a scenario's file name may hold any byte, and JSON text
// must be UTF-8, so nlohmann's dump() throws on such a string and the file is left empty.
// Here a byte that is not part of valid UTF-8 is written as U+FFFD instead; every other
// character is written as it is.
//
// A template over the JSON type so base needs no JSON library: works for nlohmann::json and
// nlohmann::ordered_json alike.

#include <string>

namespace aerie {

template <class Json>
std::string json_text(const Json& value, int indent = 2) {
  return value.dump(indent, ' ', false, Json::error_handler_t::replace);
}

}  // namespace aerie
