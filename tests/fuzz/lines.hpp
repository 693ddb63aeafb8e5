#pragma once

// Calls on_line for every line of `text` (without its `end` character),
// the last one too when the text does not end with `end`: the targets whose
// parser takes one line of a log at a time.

#include <algorithm>
#include <cstddef>
#include <string_view>

namespace uvms::fuzz {

template <typename OnLine>
void forEachLine(std::string_view text, char end, OnLine&& on_line) {
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t stop = std::min(text.find(end, start), text.size());
    on_line(text.substr(start, stop - start));
    start = stop + 1;
  }
}

}  // namespace uvms::fuzz
