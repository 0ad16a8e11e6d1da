// Switches LC_NUMERIC to a locale with a decimal comma (as a Qt GUI may, by
// calling setlocale(LC_ALL, "")) for the life of the object, to show that the
// readers and writers do not depend on the C locale. isActive() is false when
// no such locale is installed. The build compiles de_DE.UTF-8 into the build
// tree (tests/CMakeLists.txt) and then defines KINESIM_COMMA_LOCALE_BUILT:
// such a build must find it, so a missing locale is a failure, not a skip.
#pragma once

#include <gtest/gtest.h>

#include <clocale>
#include <string>

namespace kinesim::test {

class CommaLocale {
 public:
  CommaLocale() : saved_(std::setlocale(LC_NUMERIC, nullptr)) {
    for (const char* name : {"de_DE.UTF-8", "de_DE.utf8", "fr_FR.UTF-8", "fr_FR.utf8", "de_DE"})
      if (std::setlocale(LC_NUMERIC, name) && std::string(localeconv()->decimal_point) == ",") {
        active_ = true;
        return;
      }
    std::setlocale(LC_NUMERIC, saved_.c_str());
  }
  ~CommaLocale() { std::setlocale(LC_NUMERIC, saved_.c_str()); }
  CommaLocale(const CommaLocale&) = delete;
  CommaLocale& operator=(const CommaLocale&) = delete;
  bool isActive() const { return active_; }

 private:
  std::string saved_;
  bool active_ = false;
};

}  // namespace kinesim::test

// Skips the test when no decimal-comma locale exists, unless the build made
// one (then its absence fails the test).
#ifdef KINESIM_COMMA_LOCALE_BUILT
#define KINESIM_REQUIRE_COMMA_LOCALE(locale) \
  ASSERT_TRUE((locale).isActive()) << "the build's de_DE.UTF-8 (LOCPATH) was not found"
#else
#define KINESIM_REQUIRE_COMMA_LOCALE(locale) \
  if (!(locale).isActive()) GTEST_SKIP() << "no locale with a decimal comma is installed"
#endif
