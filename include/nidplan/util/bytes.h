#pragma once
// Values packed into a byte string and read back exactly (the bits of a double, not its text),
// for trials sent to another process (trial_executor.h): the same bytes give the same trial.

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace nidplan::util {

class ByteWriter {
 public:
  template <class T>
  ByteWriter& put(T value) {
    static_assert(std::is_arithmetic_v<T>, "numbers only");
    out_.append(reinterpret_cast<const char*>(&value), sizeof value);
    return *this;
  }
  ByteWriter& put(const std::string& text) {
    put<std::uint64_t>(text.size());
    out_ += text;
    return *this;
  }
  const std::string& bytes() const { return out_; }

 private:
  std::string out_;
};

/// std::runtime_error when asked for more than the bytes hold.
class ByteReader {
 public:
  explicit ByteReader(const std::string& bytes) : in_(bytes) {}
  template <class T>
  T get() {
    static_assert(std::is_arithmetic_v<T>, "numbers only");
    T value;
    std::memcpy(&value, take(sizeof value), sizeof value);
    return value;
  }
  std::string text() {
    const std::uint64_t n = get<std::uint64_t>();
    if (n > in_.size() - at_)
      throw std::runtime_error("a trial's bytes end inside a text");
    const char* p = take(static_cast<std::size_t>(n));
    return std::string(p, static_cast<std::size_t>(n));
  }
  bool done() const { return at_ == in_.size(); }

 private:
  const char* take(std::size_t n) {
    if (n > in_.size() - at_)
      throw std::runtime_error("a trial's bytes end early");
    const char* p = in_.data() + at_;
    at_ += n;
    return p;
  }
  const std::string& in_;
  std::size_t at_ = 0;
};

}  // namespace nidplan::util
