// SPDX-License-Identifier: GPL-3.0-or-later
// The export tables' readers on arbitrary bytes (the first byte picks strides, events or summary):
// a ParseError with a line and one line of text, or a table that the writer puts back into text
// reading back to the very same text.
#include "core/io/errors.h"
#include "core/io/export/tables_csv.h"

#include <cstdint>
#include <cstdlib>
#include <sstream>

namespace {

template <class Write> std::string written(Write write) {
  std::ostringstream out;
  write(out);
  return out.str();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    gt::AnalysisResult r;
    std::string once, twice;
    switch (data[0] % 3) {
    case 0:
      r.strides = gt::io::parseStridesCsv(text, "strides.csv");
      once = written([&](std::ostream& o) { gt::io::writeStridesCsv(r, o); });
      r.strides = gt::io::parseStridesCsv(once, "written");
      twice = written([&](std::ostream& o) { gt::io::writeStridesCsv(r, o); });
      break;
    case 1:
      r.events = gt::io::parseEventsCsv(text, "events.csv");
      once = written([&](std::ostream& o) { gt::io::writeEventsCsv(r, o); });
      r.events = gt::io::parseEventsCsv(once, "written");
      twice = written([&](std::ostream& o) { gt::io::writeEventsCsv(r, o); });
      break;
    default:
      gt::io::parseSummaryCsv(text, "summary.csv", r);
      once = written([&](std::ostream& o) { gt::io::writeSummaryCsv(r, o); });
      gt::io::parseSummaryCsv(once, "written", r);
      twice = written([&](std::ostream& o) { gt::io::writeSummaryCsv(r, o); });
      break;
    }
    if (once != twice) std::abort();
  } catch (const gt::io::ParseError& e) {
    if (e.line == 0 || std::string_view(e.what()).find('\n') != std::string_view::npos) std::abort();
  }
  return 0;
}
