// libkinesim_cvode must keep SUNDIALS to itself: no SUNDIALS (or other
// non-API) symbol in its dynamic symbol table, no SUNDIALS shared library in
// the process, next to Simbody which exports N_V* functions of its own.
#include <dlfcn.h>
#include <gtest/gtest.h>
#include <link.h>

#include <cstdio>
#include <regex>
#include <string>
#include <vector>

#include "core/cvode/integrator.h"

namespace kinesim::cvode {
namespace {

std::string getLibraryPath() {
  Dl_info info{};
  // Any function of ours tells which file it was loaded from.
  if (!dladdr(reinterpret_cast<void*>(&integrate), &info) || !info.dli_fname) return "";
  return info.dli_fname;
}

std::vector<std::string> getLoadedLibraries() {
  std::vector<std::string> names;
  dl_iterate_phdr(
      [](dl_phdr_info* info, size_t, void* data) {
        static_cast<std::vector<std::string>*>(data)->push_back(info->dlpi_name);
        return 0;
      },
      &names);
  return names;
}

TEST(ExportsTest, LibraryIsSharedAndSundialsIsNotLoadedSeparately) {
  const std::string path = getLibraryPath();
  EXPECT_NE(path.find("libkinesim_cvode.so"), std::string::npos) << path;
  bool simbodyMath = false;
  for (const std::string& name : getLoadedLibraries()) {
    EXPECT_EQ(name.find("libsundials"), std::string::npos) << name;
    if (name.find("libSimTKmath") != std::string::npos) simbodyMath = true;
  }
  EXPECT_TRUE(simbodyMath) << "the test means something only next to Simbody";
}

TEST(ExportsTest, DynamicLookupFindsNoSundialsFunctionInOurLibrary) {
  void* library = dlopen(getLibraryPath().c_str(), RTLD_LAZY | RTLD_NOLOAD);
  ASSERT_NE(library, nullptr) << dlerror();
  // dlsym on a handle searches that library and what it depends on.
  EXPECT_NE(dlsym(library, "malloc"), nullptr);
  for (const char* name :
       {"CVodeCreate", "CVode", "CVodeReInit", "N_VNew_Serial", "N_VDestroy", "N_VLinearSum",
        "SUNContext_Create", "SUNDenseMatrix", "SUNLinSol_Dense", "SUNRpowerR", "denseGETRF"}) {
    EXPECT_EQ(dlsym(library, name), nullptr) << name;
  }
  dlclose(library);
}

TEST(ExportsTest, NmListsOnlyOurApiAndStandardLibraryInstances) {
  const std::string command = "nm -D --defined-only '" + getLibraryPath() + "' 2>/dev/null";
  FILE* pipe = popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::vector<std::string> names;
  char line[4096];
  while (std::fgets(line, sizeof line, pipe)) {
    std::string text(line);
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
    const size_t space = text.rfind(' ');
    if (space != std::string::npos) names.push_back(text.substr(space + 1));
  }
  const int status = pclose(pipe);
  if (names.empty() && status != 0) GTEST_SKIP() << "nm is not available";

  // Mangled names of kinesim::cvode (functions, vtables, type info), of the
  // C++ standard library's templates (they keep default visibility), and the
  // markers the linker adds to every shared library.
  const std::regex allowed(
      "_ZN?K?7kinesim5cvode.*|_ZT[VIS]N7kinesim5cvode.*|_Z[NTZ]?[VIS]?K?N?St.*|_ZN?K?9__gnu_cxx.*|"
      "_init|_fini|_edata|_end|__bss_start");
  int ours = 0;
  for (const std::string& name : names) {
    EXPECT_TRUE(std::regex_match(name, allowed)) << "exported: " << name;
    if (name.find("7kinesim5cvode") != std::string::npos) ++ours;
  }
  std::printf("%zu exported symbols, %d of kinesim::cvode\n", names.size(), ours);
  EXPECT_GT(ours, 10);
}

}  // namespace
}  // namespace kinesim::cvode
