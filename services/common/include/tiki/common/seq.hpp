// Helpers for the C types idlc generates: bounded sequences (_buffer/_length/_maximum/_release) and
// bounded strings (char arrays).
#pragma once

#include <algorithm>
#include <cstring>
#include <span>
#include <string>
#include <string_view>

#include <dds/dds.h>

namespace tiki {

// The elements of a sequence as a span.
template <class Seq>
auto view(const Seq& s) {
  using E = std::remove_pointer_t<decltype(s._buffer)>;
  return std::span<const E>(s._buffer, s._buffer != nullptr ? s._length : 0);
}
template <class Seq>
auto view_mut(Seq& s) {
  using E = std::remove_pointer_t<decltype(s._buffer)>;
  return std::span<E>(s._buffer, s._buffer != nullptr ? s._length : 0);
}

// Appends one element; the buffer is owned by the sequence (freed with the sample).
template <class Seq, class E>
void push(Seq& s, const E& e) {
  if (s._length == s._maximum || s._buffer == nullptr) {
    const std::uint32_t cap = std::max<std::uint32_t>(4, s._maximum * 2);
    auto* b = static_cast<E*>(dds_realloc(s._buffer, cap * sizeof(E)));
    // Zeroed spare room: the sample's free walks nested sequences of every allocated element.
    std::memset(static_cast<void*>(b + s._maximum), 0, (cap - s._maximum) * sizeof(E));
    s._buffer = b;
    s._maximum = cap;
    s._release = true;
  }
  s._buffer[s._length++] = e;
}

template <class Seq>
void clear(Seq& s) {
  s._length = 0;
}

// Copies text into a bounded string, truncating what does not fit.
template <std::size_t N>
void set_str(char (&dst)[N], std::string_view src) {
  const std::size_t n = std::min(N - 1, src.size());
  std::memcpy(dst, src.data(), n);
  dst[n] = '\0';
}

template <std::size_t N>
std::string str(const char (&src)[N]) {
  return std::string(src, ::strnlen(src, N));
}

}  // namespace tiki
