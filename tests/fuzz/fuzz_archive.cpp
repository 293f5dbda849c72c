// SPDX-License-Identifier: GPL-3.0-or-later
// The patient archive reader on arbitrary bytes: a LibraryError of one line, or contents whose
// every file name is a plain name (nothing that could climb out of the library folder).
#include "core/io/library/archive.h"

#include <cstdint>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  try {
    const gt::io::library::ArchiveContents c = gt::io::library::readArchive(bytes, "fuzz passphrase", "fuzz.gta");
    for (const gt::io::library::ArchiveFile& f : c.sessions) {
      if (f.name.empty() || f.name.find('/') != std::string::npos || f.name[0] == '.') std::abort();
    }
  } catch (const gt::io::library::LibraryError& e) {
    if (std::string_view(e.what()).find('\n') != std::string_view::npos) std::abort();
  }
  return 0;
}
