#pragma once
// Reads a fuzz input as the script of a vendor library's answers (the
// scripted libHD.so and libdhd.so): each answer reads one control byte c
// (0 once the script is used up, so a short script is a healthy device):
//   c <  0xC0  the answer a healthy device would give;
//   c <  0xE0  a special value picked by the next byte from a table;
//   c >= 0xE0  the raw bytes that follow, as the value's own type.
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <vector>

namespace haptic::fuzz {

enum class Pick { nominal, special, raw };

class ScriptReader {
 public:
  void reset(const std::uint8_t* script, std::size_t size) {
    script_.assign(script, script + size);
    at_ = 0;
    control_ = 0;
  }

  std::uint8_t byte() { return at_ < script_.size() ? script_[at_++] : 0; }

  // Reads a control byte; control() keeps it (a nominal answer may use it
  // to choose among healthy ones).
  Pick pick() {
    control_ = byte();
    return control_ < 0xC0 ? Pick::nominal : control_ < 0xE0 ? Pick::special : Pick::raw;
  }
  std::uint8_t control() const { return control_; }

  template <class T>
  T raw() {
    T v{};
    const std::size_t n = std::min(sizeof(T), script_.size() - std::min(at_, script_.size()));
    std::memcpy(&v, script_.data() + at_, n);
    at_ += n;
    return v;
  }

  template <class T, std::size_t N>
  T special(const std::array<T, N>& table) {
    return table[byte() % N];
  }

  // One answer: `nominal`, one of `odd`, or the raw bytes of a T.
  template <class T, std::size_t N>
  T answer(T nominal, const std::array<T, N>& odd) {
    switch (pick()) {
      case Pick::nominal: return nominal;
      case Pick::special: return special(odd);
      case Pick::raw: return raw<T>();
    }
    return nominal;
  }

  // A string answer: the nominal one the control byte picks, one of four
  // odd ones (NULL, "", 300 characters, not UTF-8), or raw_text(). Valid
  // until the next string answer.
  const char* text(std::span<const char* const> nominals) {
    switch (pick()) {
      case Pick::nominal: return nominals[control_ % nominals.size()];
      case Pick::special:
        switch (byte() % 4) {
          case 0: return nullptr;
          case 1: return "";
          case 2: text_.assign(300, 'x'); return text_.c_str();
          default: return "\xff\xfe not UTF-8 \xc3";
        }
      case Pick::raw: break;
    }
    return raw_text();
  }
  // Up to 63 raw bytes (a length byte, then the bytes) as a string.
  const char* raw_text() {
    text_.assign(byte() % 64, '\0');
    for (char& c : text_) c = static_cast<char>(byte());
    return text_.c_str();
  }

 private:
  std::vector<std::uint8_t> script_;
  std::size_t at_ = 0;
  std::uint8_t control_ = 0;
  std::string text_;  // the last string answer, kept alive for the caller
};

}  // namespace haptic::fuzz
