// SPDX-License-Identifier: GPL-3.0-or-later
#include "core/io/session/session.h"

#include <QTemporaryDir>
#include <QtTest>

#include <sqlite3.h>

#include <atomic>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <thread>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace gt;
using namespace gt::io;
using namespace gt::io::session;

namespace {

SessionInfo kitInfo() {
  SessionInfo info;
  info.patientId = "P-0042";
  info.patientName = "Ada Example";
  info.date = "2024-03-05T10:00:00";
  info.clinician = "Dr. Who";
  info.notes = "first visit";
  info.kitId = "GT-KIT-7";
  info.firmware = "1.0.0";
  info.source = Source::Kit;
  info.rateHz = 100.0;
  // Slot order deliberately differs from the segment order, so the mapping is exercised.
  info.streams = {
      StreamInfo{"/dev/rfcomm0", {Segment::RightShank, Segment::LeftThigh, Segment::RightThigh, Segment::LeftShank}}};
  return info;
}

kit::SampleFrame frameOf(std::int64_t i) {
  kit::SampleFrame f;
  f.counter = static_cast<std::uint32_t>(i);
  for (std::size_t s = 0; s < 4; ++s) {
    f.ranges[s] = kit::RangeCodes{static_cast<std::uint8_t>(s), 3};
    for (std::size_t k = 0; k < 6; ++k)
      f.raw[s][k] = static_cast<std::int16_t>((i * 13 + static_cast<std::int64_t>(s * 100 + k)) % 30000);
  }
  return f;
}

std::int64_t sampleCount(const std::string& path) {
  sqlite3* db = nullptr;
  sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr);
  sqlite3_stmt* st = nullptr;
  sqlite3_prepare_v2(db, "SELECT count(*) FROM sample", -1, &st, nullptr);
  std::int64_t n = -1;
  if (sqlite3_step(st) == SQLITE_ROW) n = sqlite3_column_int64(st, 0);
  sqlite3_finalize(st);
  sqlite3_close(db);
  return n;
}

mode_t modeOf(const std::string& path) {
  struct stat st {};
  ::stat(path.c_str(), &st);
  return st.st_mode & 0777;
}

} // namespace

class TestSession : public QObject {
  Q_OBJECT
  QTemporaryDir dir_;
  std::string path(const char* name) const { return dir_.filePath(name).toStdString(); }

private slots:
  // Issue 15: the details entered for the patient come back with the file and reach the
  // recording's metadata (what the app and the report read); a key not in kPatientMetaKeys is
  // not stored, and a pseudonymised copy drops them with the name (it keeps only what is listed
  // as safe).
  void kitSession_keepsThePatientsDetails() {
    const std::string p = path("patient.gts");
    SessionInfo info = kitInfo();
    info.patient = {{"age_years", "67"},         {"birth_year", "1957"},    {"sex", "female"},
                    {"height_m", "1.64"},        {"affected_side", "left"}, {"walking_aid", "cane"},
                    {"favourite_colour", "blue"}};
    {
      auto rec = Recorder::create(p, info);
      for (std::int64_t i = 0; i < 10; ++i) rec->appendKit(i, frameOf(i));
      rec->close();
    }
    const SessionContents c = readSession(p);
    info.patient.erase("favourite_colour");
    QVERIFY(c.info.patient == info.patient);
    QVERIFY(readMeta(p).count("favourite_colour") == 0);
    const Recording r = loadSessionRecording(p);
    for (const auto& [key, value] : info.patient) QCOMPARE(r.metadata.at(key), value);
    QCOMPARE(r.metadata.at("patient_name"), std::string("Ada Example"));
    QCOMPARE(r.metadata.at("clinician"), std::string("Dr. Who"));
    QCOMPARE(r.metadata.at("notes"), std::string("first visit"));
    const std::string copy = path("patient-shared.gts");
    std::filesystem::copy_file(p, copy);
    pseudonymise(copy, "S-01");
    const auto shared = readMeta(copy);
    QVERIFY(shared.count("birth_year") == 0);
    QVERIFY(shared.count("patient_name") == 0);
    QVERIFY(shared.count("age_years") == 0 && shared.count("walking_aid") == 0);
  }

  // Issue 15 item 2: the kit restarted mid-recording (its counter went back to 0; the decoder
  // keeps the indices increasing). The recording read back names the first sample after the
  // restart, and only that one, so that the analysis splits and calibrates again there.
  void kitSession_counterRestart_isKeptAtItsSample() {
    const std::string p = path("restart.gts");
    {
      auto rec = Recorder::create(p, kitInfo());
      for (std::int64_t i = 0; i < 300; ++i) {
        kit::SampleFrame f = frameOf(i);
        if (i >= 200) f.counter = static_cast<std::uint32_t>(i - 200); // restarted at 0
        rec->appendKit(i, f);
      }
      rec->close();
    }
    const Recording r = loadSessionRecording(p);
    QCOMPARE(r.counterRestartIndices.size(), std::size_t{1});
    QCOMPARE(r.counterRestartIndices[0], std::int64_t{200});
    // A counter that only wraps (2^32 - 1 to 0) did not restart.
    const std::string q = path("wrap.gts");
    {
      auto rec = Recorder::create(q, kitInfo());
      for (std::int64_t i = 0; i < 20; ++i) {
        kit::SampleFrame f = frameOf(i);
        f.counter = static_cast<std::uint32_t>(0xFFFFFFF6u + static_cast<std::uint32_t>(i));
        rec->appendKit(i, f);
      }
      rec->close();
    }
    QVERIFY(loadSessionRecording(q).counterRestartIndices.empty());
  }

  // Issue 15: a trial starts at 0 s, whatever the kit's counter read when it began.
  void kitSession_timeStartsAtTheTrial() {
    const std::string p = path("midstream.gts");
    {
      auto rec = Recorder::create(p, kitInfo());
      for (std::int64_t i = 3139; i < 3339; ++i) rec->appendKit(i, frameOf(i));
      rec->close();
    }
    const Recording r = loadSessionRecording(p);
    QCOMPARE(r.frames.front().index, 3139);
    QCOMPARE(r.timeS(0), 0.0);
    // 199 sample periods at 100 Hz, to the rounding of the stored start.
    QVERIFY(std::abs(r.timeS(r.frames.size() - 1) - 1.99) < 1e-9);
    // The kit's rate confirmed after the first sample (its STATUS): the start follows it.
    const std::string q = path("midstream-50hz.gts");
    {
      auto rec = Recorder::create(q, kitInfo());
      rec->appendKit(3139, frameOf(3139));
      rec->setMeta("rate_hz", "50");
      for (std::int64_t i = 3140; i < 3240; ++i) rec->appendKit(i, frameOf(i));
      rec->close();
    }
    const Recording r50 = loadSessionRecording(q);
    QCOMPARE(r50.rateHz, 50.0);
    QCOMPARE(r50.timeS(0), 0.0);
  }

  void kitSession_roundTripsMetadataSamplesAndLog() {
    const std::string p = path("roundtrip.gts");
    {
      auto rec = Recorder::create(p, kitInfo());
      for (std::int64_t i = 0; i < 300; ++i) {
        if (i >= 100 && i < 130) continue; // a 30-sample gap
        rec->appendKit(i, frameOf(i));
      }
      rec->log(LinkEvent{"disconnect", 0, 99, 0, "link dropped", {}});
      rec->addMarker(Marker{150, "patient turns"});
      rec->close();
    }
    // A clean close leaves one file: no -wal, no -shm, no journal.
    QVERIFY(!std::filesystem::exists(p + "-wal"));
    QVERIFY(!std::filesystem::exists(p + "-shm"));
    const SessionContents c = readSession(p);
    QCOMPARE(c.schemaVersion, kSchemaVersion);
    QVERIFY(!c.interrupted);
    QCOMPARE(c.info.patientId, std::string("P-0042"));
    QCOMPARE(c.info.patientName, std::string("Ada Example"));
    QCOMPARE(c.info.clinician, std::string("Dr. Who"));
    QCOMPARE(c.info.notes, std::string("first visit"));
    QCOMPARE(c.info.kitId, std::string("GT-KIT-7"));
    QVERIFY(c.info.streams[0].segments == kitInfo().streams[0].segments);
    QCOMPARE(c.sampleRows, 270);
    QCOMPARE(c.markers.size(), std::size_t{1});
    QCOMPARE(c.markers[0].label, std::string("patient turns"));
    // The recorder logs the gap itself, from the sample indices.
    const auto gap = std::find_if(c.events.begin(), c.events.end(), [](const LinkEvent& e) { return e.kind == "gap"; });
    QVERIFY(gap != c.events.end());
    QCOMPARE(gap->atIndex, 100);
    QCOMPARE(gap->count, 30);
    QVERIFY(std::any_of(c.events.begin(), c.events.end(), [](const LinkEvent& e) { return e.kind == "disconnect"; }));

    const Recording r = loadSessionRecording(p);
    QCOMPARE(r.frames.size(), std::size_t{270});
    QCOMPARE(r.rateHz, 100.0);
    QCOMPARE(r.gaps().size(), std::size_t{1});
    QCOMPARE(r.gaps()[0].missingCount, 30);
    // Slot 0 is the right shank: its values are slot 0's raw counts, converted with slot 0's ranges.
    const kit::SampleFrame f = frameOf(200);
    const auto it = std::find_if(r.frames.begin(), r.frames.end(), [](const Frame& x) { return x.index == 200; });
    QVERIFY(it != r.frames.end());
    const ImuSample expected = kit::toImuSample(f.raw[0], f.ranges[0]);
    QCOMPARE(it->imu[index(Segment::RightShank)].accSensorMs2, expected.accSensorMs2);
    QCOMPARE(it->imu[index(Segment::RightShank)].gyrSensorRadS, expected.gyrSensorRadS);
    QCOMPARE(r.ranges[index(Segment::RightShank)].accFullScaleMs2, 2.0 * 9.80665);
    QVERIFY(std::any_of(r.warnings.begin(), r.warnings.end(),
                        [](const std::string& w) { return w.find("30 samples") != std::string::npos; }));
    // The seconds to one sample period, the precision they have (issue 16: "0.300000 s").
    QVERIFY(std::find(r.warnings.begin(), r.warnings.end(),
                      "the link lost 30 samples (0.30 s); the gaps are kept as gaps") != r.warnings.end());
  }

  void files_areOwnerOnlyWhateverTheUmask() {
    const mode_t old = ::umask(0);
    const std::string p = path("mode.gts");
    {
      auto rec = Recorder::create(p, kitInfo());
      rec->appendKit(0, frameOf(0));
      rec->commit();
      QCOMPARE(modeOf(p), mode_t{0600});
      QVERIFY(std::filesystem::exists(p + "-wal")); // write-ahead log while recording
      QCOMPARE(modeOf(p + "-wal"), mode_t{0600});
      QCOMPARE(modeOf(p + "-shm"), mode_t{0600});
      rec->close();
    }
    // A umask that would leave the owner unable to write must not break recording either.
    ::umask(0277);
    const std::string q = path("mode2.gts");
    {
      auto rec = Recorder::create(q, kitInfo());
      rec->appendKit(0, frameOf(0));
      rec->close();
    }
    ::umask(old);
    QCOMPARE(modeOf(q), mode_t{0600});
    QCOMPARE(readSession(q).sampleRows, 1);
  }

  void existingFile_isNeverOverwritten() {
    const std::string p = path("exists.gts");
    Recorder::create(p, kitInfo())->close();
    QVERIFY_THROWS_EXCEPTION(SessionError, Recorder::create(p, kitInfo()));
  }

  void killedRecorder_losesAtMostTheLast200ms() {
    const std::string p = path("killed.gts");
    int pipeFd[2];
    QCOMPARE(::pipe(pipeFd), 0);
    const pid_t child = ::fork();
    if (child == 0) {
      ::close(pipeFd[0]);
      try {
        auto rec = Recorder::create(p, kitInfo());
        for (std::int64_t i = 0;; ++i) {
          rec->appendKit(i, frameOf(i));
          // Tell the parent each sample handed to the recorder, then pace at 100 Hz.
          if (::write(pipeFd[1], &i, sizeof i) != sizeof i) ::_exit(3);
          std::this_thread::sleep_for(std::chrono::milliseconds(10));
        }
      } catch (...) {
        ::_exit(2);
      }
    }
    ::close(pipeFd[1]);
    // Killed once it has handed over 153 samples (a moment between two commits, not after a
    // fixed wall-clock time: on a loaded machine the child may be slow to get there).
    std::int64_t last = -1, v = 0;
    while (last < 153 && ::read(pipeFd[0], &v, sizeof v) == sizeof v) last = v;
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(child, &status, 0);
    QVERIFY(WIFSIGNALED(status));
    while (::read(pipeFd[0], &v, sizeof v) == sizeof v) last = v;
    ::close(pipeFd[0]);
    QVERIFY(last > 100);

    QCOMPARE(findInterruptedSessions(dir_.path().toStdString()), std::vector<std::string>{p});
    const SessionContents c = readSession(p);
    QVERIFY(c.interrupted);
    // 200 ms at 100 Hz is 20 samples.
    QVERIFY2(c.sampleRows >= last + 1 - 20, qPrintable(QString("saved %1 of %2").arg(c.sampleRows).arg(last + 1)));
    QCOMPARE(recoverInterrupted(p), c.sampleRows);
    const SessionContents after = readSession(p);
    QVERIFY(!after.interrupted);
    QVERIFY(std::any_of(after.events.begin(), after.events.end(),
                        [](const LinkEvent& e) { return e.kind == "interrupted"; }));
    QVERIFY(!std::filesystem::exists(p + "-wal"));
    QVERIFY(findInterruptedSessions(dir_.path().toStdString()).empty());
    QCOMPARE(static_cast<std::int64_t>(loadSessionRecording(p).frames.size()), c.sampleRows);
  }

  void analysisCachedWhileRecording_doesNotStopTheRecording() {
    // `analyze` (or the app) stores its result in the session being recorded; the recorder must
    // wait for that write, not stop with "database is locked".
    const std::string p = path("busy.gts");
    auto rec = Recorder::create(p, kitInfo(), RecorderOptions{std::chrono::milliseconds(0)});
    rec->appendKit(0, frameOf(0));
    rec->commit();
    std::atomic<bool> done{false};
    std::atomic<int> stored{0};
    std::thread analyser([&] {
      const std::string json(200000, 'x'); // a long write, so the two really overlap
      for (int k = 0; k < 30 && !done; ++k) {
        try {
          storeAnalysis(p, "test", json);
          ++stored;
        } catch (const SessionError&) {
          // The analyser's own timeout is not under test here.
        }
      }
    });
    // A second writer that holds the lock for longer than SQLite's default of no waiting.
    std::thread holder([&] {
      sqlite3* db = nullptr;
      sqlite3_open_v2(p.c_str(), &db, SQLITE_OPEN_READWRITE, nullptr);
      sqlite3_busy_timeout(db, 5000);
      for (int k = 0; k < 5; ++k) {
        if (sqlite3_exec(db, "BEGIN IMMEDIATE", nullptr, nullptr, nullptr) == SQLITE_OK) {
          std::this_thread::sleep_for(std::chrono::milliseconds(300));
          sqlite3_exec(db, "COMMIT", nullptr, nullptr, nullptr);
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
      sqlite3_close(db);
    });
    std::int64_t i = 1;
    try {
      for (; i < 800; ++i) {
        rec->appendKit(i, frameOf(i));
        rec->commit();
      }
    } catch (const SessionError& e) {
      done = true;
      analyser.join();
      holder.join();
      QFAIL(qPrintable(QString("recording stopped at sample %1: %2").arg(i).arg(e.what())));
    }
    done = true;
    analyser.join();
    holder.join();
    rec->close();
    QVERIFY(stored > 0);
    QCOMPARE(sampleCount(p), std::int64_t{800});
    QVERIFY(readSession(p).analysisJson.has_value());
  }

  void fullDisk_stopsWithAClearMessageAndKeepsWhatWasCommitted() {
    const std::string p = path("full.gts");
    auto rec = Recorder::create(p, kitInfo(), RecorderOptions{std::chrono::milliseconds(0)});
    for (std::int64_t i = 0; i < 50; ++i) rec->appendKit(i, frameOf(i));
    // RLIMIT_FSIZE stands in for a full disk (a small tmpfs would need root); with SIGXFSZ
    // ignored, a write beyond the limit fails with EFBIG as it would with ENOSPC.
    const auto oldHandler = std::signal(SIGXFSZ, SIG_IGN);
    rlimit old{};
    ::getrlimit(RLIMIT_FSIZE, &old);
    const auto size = std::max(std::filesystem::file_size(p), std::filesystem::file_size(p + "-wal"));
    rlimit tight = old;
    tight.rlim_cur = size + 64 * 1024;
    ::setrlimit(RLIMIT_FSIZE, &tight);
    std::string message;
    std::int64_t appended = 50;
    try {
      for (; appended < 100000; ++appended) rec->appendKit(appended, frameOf(appended));
    } catch (const SessionError& e) {
      message = e.what();
    }
    ::setrlimit(RLIMIT_FSIZE, &old);
    std::signal(SIGXFSZ, oldHandler);
    QVERIFY2(message.find("disk is full") != std::string::npos, message.c_str());
    QVERIFY2(message.find(p) != std::string::npos, message.c_str());
    const std::int64_t committed = rec->committedSamples();
    QVERIFY(committed >= 50);
    QVERIFY_THROWS_EXCEPTION(SessionError, rec->appendKit(appended + 1, frameOf(appended + 1)));
    rec.reset();
    // Everything committed before the failure is there, intact.
    QCOMPARE(sampleCount(p), committed);
    const Recording r = loadSessionRecording(p);
    QCOMPARE(static_cast<std::int64_t>(r.frames.size()), committed);
    QCOMPARE(r.frames.back().index, committed - 1);
  }

  void readOnlyFolder_refusesWithAClearMessage() {
    QTemporaryDir ro;
    const std::string p = ro.filePath("s.gts").toStdString();
    ::chmod(ro.path().toLocal8Bit().constData(), 0555);
    int pipeFd[2];
    QCOMPARE(::pipe(pipeFd), 0);
    const pid_t child = ::fork();
    if (child == 0) {
      // Root ignores folder permissions: drop to an unprivileged user first, as a clinician is.
      if (::getuid() == 0 && (::setgid(65534) != 0 || ::setuid(65534) != 0)) ::_exit(4);
      std::string msg;
      try {
        Recorder::create(p, kitInfo());
        msg = "created";
      } catch (const SessionError& e) {
        msg = e.what();
      }
      if (::write(pipeFd[1], msg.data(), msg.size()) < 0) ::_exit(3);
      ::_exit(0);
    }
    ::close(pipeFd[1]);
    char buf[512] = {};
    const ssize_t n = ::read(pipeFd[0], buf, sizeof buf - 1);
    ::close(pipeFd[0]);
    ::waitpid(child, nullptr, 0);
    ::chmod(ro.path().toLocal8Bit().constData(), 0755);
    QVERIFY(n > 0);
    const std::string msg(buf);
    QVERIFY2(msg.find("read-only") != std::string::npos, msg.c_str());
    QVERIFY(!std::filesystem::exists(p));
  }

  void version1File_isMigrated() {
    // A file as version 1 of the schema wrote it (no analysis cache).
    const std::string p = path("v1.gts");
    sqlite3* db = nullptr;
    QCOMPARE(sqlite3_open(p.c_str(), &db), SQLITE_OK);
    const char* v1 = R"sql(
CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE stream(id INTEGER PRIMARY KEY, port TEXT NOT NULL);
CREATE TABLE sensor(stream INTEGER NOT NULL REFERENCES stream(id), slot INTEGER NOT NULL,
                    segment TEXT NOT NULL, PRIMARY KEY(stream, slot));
CREATE TABLE sample(stream INTEGER NOT NULL, idx INTEGER NOT NULL, time_us INTEGER,
                    ranges INTEGER, data BLOB NOT NULL, PRIMARY KEY(stream, idx)) WITHOUT ROWID;
CREATE TABLE link_event(id INTEGER PRIMARY KEY, kind TEXT NOT NULL, stream INTEGER NOT NULL,
                        at_index INTEGER NOT NULL, count INTEGER NOT NULL, message TEXT NOT NULL,
                        host_time_utc TEXT NOT NULL);
CREATE TABLE marker(id INTEGER PRIMARY KEY, idx INTEGER NOT NULL, label TEXT NOT NULL);
INSERT INTO meta VALUES('patient_id','P-1'),('source','kit'),('rate_hz','100'),('state','closed');
INSERT INTO stream VALUES(0,'/dev/rfcomm0');
INSERT INTO sensor VALUES(0,0,'left_thigh'),(0,1,'right_thigh'),(0,2,'left_shank'),(0,3,'right_shank');
INSERT INTO sample VALUES(0,0,NULL,0x33333333,zeroblob(48));
PRAGMA user_version = 1;
)sql";
    QCOMPARE(sqlite3_exec(db, v1, nullptr, nullptr, nullptr), SQLITE_OK);
    sqlite3_close(db);
    const SessionContents c = readSession(p);
    QCOMPARE(c.schemaVersion, kSchemaVersion);
    QCOMPARE(c.info.patientId, std::string("P-1"));
    QCOMPARE(c.sampleRows, 1);
    storeAnalysis(p, "gaittracker test", "{\"schema_version\": 1}");
    QCOMPARE(readSession(p).analysisJson.value_or(""), std::string("{\"schema_version\": 1}"));
  }

  void newerSchema_isRefusedClearly() {
    const std::string p = path("newer.gts");
    Recorder::create(p, kitInfo())->close();
    sqlite3* db = nullptr;
    sqlite3_open(p.c_str(), &db);
    sqlite3_exec(db, "PRAGMA user_version = 99", nullptr, nullptr, nullptr);
    sqlite3_close(db);
    try {
      readSession(p);
      QFAIL("a newer schema was read");
    } catch (const SessionError& e) {
      QVERIFY(std::string(e.what()).find("newer GaitTracker") != std::string::npos);
    }
  }

  void notASession_isRefusedClearly() {
    const std::string p = path("text.gts");
    { std::ofstream(p) << "time_s,left_thigh_acc_x\n0,1\n"; }
    QVERIFY(!looksLikeSessionFile(p));
    try {
      readSession(p);
      QFAIL("a text file was read as a session");
    } catch (const SessionError& e) {
      QVERIFY(std::string(e.what()).find("not a session file") != std::string::npos);
    }
    // A SQLite database that is no session.
    const std::string q = path("other.db");
    sqlite3* db = nullptr;
    sqlite3_open(q.c_str(), &db);
    sqlite3_exec(db, "CREATE TABLE t(x)", nullptr, nullptr, nullptr);
    sqlite3_close(db);
    QVERIFY_THROWS_EXCEPTION(SessionError, readSession(q));
  }

  void damagedSampleRow_isReportedNotRead() {
    const std::string p = path("damaged.gts");
    {
      auto rec = Recorder::create(p, kitInfo());
      for (std::int64_t i = 0; i < 10; ++i) rec->appendKit(i, frameOf(i));
      rec->close();
    }
    sqlite3* db = nullptr;
    sqlite3_open(p.c_str(), &db);
    sqlite3_exec(db, "UPDATE sample SET data = x'0102' WHERE idx = 4", nullptr, nullptr, nullptr);
    sqlite3_close(db);
    try {
      loadSessionRecording(p);
      QFAIL("a damaged row was read");
    } catch (const SessionError& e) {
      QVERIFY(std::string(e.what()).find("sample 4") != std::string::npos);
    }
  }

  void localFolder_givesNoNetworkWarning() { QVERIFY(networkFileSystemWarning(dir_.path().toStdString()).empty()); }
};

QTEST_GUILESS_MAIN(TestSession)
#include "test_session.moc"
