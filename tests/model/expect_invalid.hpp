#pragma once
// CHECK that an expression throws std::invalid_argument whose message contains every given fragment.
#include <doctest/doctest.h>

#include <initializer_list>
#include <stdexcept>
#include <string>
#include <string_view>

namespace chanfrac::test {

template <class F>
void check_invalid(F&& f, std::initializer_list<std::string_view> fragments) {
  try {
    f();
    FAIL_CHECK("no std::invalid_argument thrown");
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    for (std::string_view frag : fragments) {
      INFO("message: ", msg, " | expected fragment: ", std::string(frag));
      CHECK(msg.find(frag) != std::string::npos);
    }
  }
}

}  // namespace chanfrac::test
