#pragma once
// Test helpers: a message's fields as JSON (snake_case names as in common.xml), and sample
// values that give every field a distinct, exactly representable value. 64-bit integers are
// decimal strings so that JavaScript reads them without rounding; char[N] fields are strings.

#include <array>
#include <cstdint>
#include <string>
#include <type_traits>

#include <nlohmann/json.hpp>

#include "aerie/mavlink/messages.hpp"

namespace aerie::mavlink::test {

template <class T>
nlohmann::json field_json(const T& value) {
  if constexpr (std::is_same_v<T, std::uint64_t> || std::is_same_v<T, std::int64_t>) {
    return std::to_string(value);
  } else if constexpr (std::is_floating_point_v<T>) {
    return static_cast<double>(value);
  } else {
    return value;
  }
}
template <std::size_t N>
nlohmann::json field_json(const std::array<char, N>& value) {
  return std::string(text_of(value));
}
template <class T, std::size_t N>
nlohmann::json field_json(const std::array<T, N>& value) {
  nlohmann::json out = nlohmann::json::array();
  for (const T& element : value) out.push_back(field_json(element));
  return out;
}

template <class M>
nlohmann::json message_json(const M& message) {
  nlohmann::json fields = nlohmann::json::object();
  M::fields(message, [&fields](std::string_view name, const auto& field) {
    fields[std::string(name)] = field_json(field);
  });
  return fields;
}

// Sample value number n of a field of type T.
template <class T>
void sample(T& value, int n) {
  if constexpr (std::is_same_v<T, std::uint64_t>) {
    value = 0x0102030405060708ULL + static_cast<std::uint64_t>(n);
  } else if constexpr (std::is_same_v<T, std::int64_t>) {
    value = -0x0102030405060708LL - n;
  } else if constexpr (std::is_floating_point_v<T>) {
    value = static_cast<T>(n * 0.75 - 10.5);
  } else if constexpr (std::is_signed_v<T>) {
    value = static_cast<T>(-(n % 100) - 1);
  } else {
    value = static_cast<T>(n * 37 + 11);
  }
}
template <std::size_t N>
void sample(std::array<char, N>& value, int n) {
  std::string text = "f" + std::to_string(n) + "-";
  while (text.size() < N) text += static_cast<char>('a' + (text.size() % 26));
  // Odd samples fill the field to the last byte (no NUL), even ones leave it short.
  set_text(value, n % 2 == 1 ? std::string_view(text) : std::string_view(text).substr(0, N / 2));
}
template <class T, std::size_t N>
void sample(std::array<T, N>& value, int n) {
  for (std::size_t i = 0; i < N; ++i) sample(value[i], n + static_cast<int>(i));
}

template <class M>
M sample_message(int seed) {
  M message{};
  int n = seed;
  M::fields(message, [&n](std::string_view, auto& field) { sample(field, n++); });
  return message;
}

}  // namespace aerie::mavlink::test
