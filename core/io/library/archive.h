// SPDX-License-Identifier: GPL-3.0-or-later
// A patient's sessions as one file for a colleague, and back (docs/library.md). Always an
// explicit user action. Optionally pseudonymised (the patient id replaced, names, notes, titles,
// marker labels, device paths and cached analyses dropped, file names replaced) and encrypted
// with a passphrase: Argon2id (libsodium crypto_pwhash) derives the key, XChaCha20-Poly1305
// (crypto_secretstream) seals the content in 64 KiB chunks, so a wrong passphrase or a changed
// byte is detected, never read as garbage.
#pragma once

#include "core/io/library/library.h"

#include <string>
#include <string_view>
#include <vector>

namespace gt::io::library {

struct ArchiveOptions {
  bool pseudonymise = false;
  std::string pseudonym;  // empty: a random one ("PSN-" and 8 hex digits)
  std::string passphrase; // empty: not encrypted
};

struct ArchiveSummary {
  std::string patientId; // as written in the archive (the pseudonym when pseudonymised)
  int sessions = 0;
  bool pseudonymised = false;
  bool encrypted = false;
};

// Every session of `patientId` in the library, into `archivePath` (owner-only). Throws
// LibraryError, session::SessionError or IoError; nothing is left behind on failure.
ArchiveSummary exportPatient(const Library& library, const std::string& patientId, const std::string& archivePath,
                             const ArchiveOptions& options);

bool archiveIsEncrypted(const std::string& archivePath);

struct ArchiveFile {
  std::string name;
  std::string data;
};
struct ArchiveContents {
  ArchiveSummary summary;
  std::vector<ArchiveFile> sessions; // names checked to be plain file names; contents not yet read
};
// An archive's bytes decrypted and unpacked. Throws LibraryError (`where` names the file).
ArchiveContents readArchive(std::string_view bytes, const std::string& passphrase, const std::string& where);

struct ImportSummary {
  ArchiveSummary archive;
  std::vector<std::string> imported; // file names added to the library folder
  std::vector<std::string> skipped;  // already there, byte for byte
};

// The archive's sessions into the library's folder: never overwriting (a name in use gets a
// suffix), each checked to be a readable session before it is kept. A wrong passphrase, a
// damaged or foreign file is a LibraryError and adds nothing.
ImportSummary importArchive(Library& library, const std::string& archivePath, const std::string& passphrase);

} // namespace gt::io::library
