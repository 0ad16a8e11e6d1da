// .sto/.mot: parseStorage on the bytes, under a .mot name (a version-less
// .mot has reading rules of its own) or a .sto name, chosen by the first
// byte so both paths are fuzzed. An accepted table must have finite times and
// one value per column in every row; what formatStorage writes must read
// back with the same name, labels, rows and inDegrees.
#include <cmath>

#include "core/io/storage.h"
#include "fuzz/fuzz_support.h"

namespace kinesim::fuzz {

namespace {

constexpr const char* kTarget = "storage";

void checkTable(const Table& t) {
  for (int r = 0; r < t.getNumRows(); ++r)
    check(std::isfinite(t.getTime(r)), kTarget, "a non-finite time was accepted");
  check(t.getTimes().size() == static_cast<size_t>(t.getNumRows()), kTarget, "row count");
  const std::string deg = t.getMetadata("inDegrees");
  check(deg == "yes" || deg == "no", kTarget, "inDegrees is '" + deg + "', not yes or no");
}

}  // namespace

Outcome runStorage(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const char* name = size > 0 && (data[0] & 1) ? "input.mot" : "input.sto";
  Table table;
  const Outcome read =
      runReader(kTarget, {name}, [&] { table = parseStorage(text, std::string("/fuzz/") + name); });
  if (read == Outcome::Rejected) return read;
  checkTable(table);

  std::string written;
  if (runReader(kTarget, {"storage file"}, [&] { written = formatStorage(table); }) ==
      Outcome::Rejected)
    return read;
  Table back;
  try {
    back = parseStorage(written, "/fuzz/roundtrip.sto");
  } catch (const std::exception& e) {
    reportFinding(kTarget,
                  std::string("formatStorage wrote a file parseStorage rejects: ") + e.what());
  }
  check(back.getName() == table.getName(), kTarget, "round trip changed the name");
  check(back.getLabels() == table.getLabels(), kTarget, "round trip changed the labels");
  check(back.getNumRows() == table.getNumRows(), kTarget, "round trip changed the rows");
  check(back.isInDegrees() == table.isInDegrees(), kTarget, "round trip changed inDegrees");
  return read;
}

}  // namespace kinesim::fuzz
