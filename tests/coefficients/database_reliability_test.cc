// The database under hostile input and concurrent write-back (issue 12, docs/reliability.md):
// comments kept, forbidden characters refused, BOM and CR line ends, hexadecimal numbers, size
// limits, a locked read-modify-write. Each failure: the message, nothing written, the file unchanged.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "shipfit/coefficients/database.h"
#include "shipfit/core/error.h"
#include "shipfit/core/file.h"
#include "test_utilities/test_paths.h"

namespace shipfit {
namespace {

namespace fs = std::filesystem;

const std::string kMariner = "coefficients/mariner.xml";
const std::string kExample = "coefficients/partial-example.xml";

#define EXPECT_CONTAINS(text, part) EXPECT_NE(std::string(text).find(part), std::string::npos) << (text)

std::string Dir(const std::string& name) {
  struct Folders {
    std::vector<std::string> paths;
    ~Folders() {
      std::error_code ignored;
      for (const auto& p : paths) fs::remove_all(p, ignored);
    }
  };
  static Folders folders;
  folders.paths.push_back(testing::TempDir("db_" + name + "_" + std::to_string(::getpid())));
  return folders.paths.back();
}

std::set<std::string> Names(const std::string& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

// The InputError of parsing `text` ("" when it parses).
std::string ParseError(const std::string& text) {
  try {
    ParseDatabase(text, "bad.xml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// The Mariner file with the first `from` replaced by `to`.
std::string Mariner(const std::string& from = "", const std::string& to = "") {
  std::string text = ReadFile(testing::SourcePath(kMariner));
  if (!from.empty()) {
    const auto pos = text.find(from);
    EXPECT_NE(pos, std::string::npos) << from;
    if (pos != std::string::npos) text.replace(pos, from.size(), to);
  }
  return text;
}

int LineOf(const std::string& text, const std::string& what) {
  const auto pos = text.find(what);
  int line = 1;
  for (std::size_t i = 0; i < pos && i < text.size(); ++i) line += text[i] == '\n';
  return line;
}

// ---- comments ------------------------------------------------------------------------------------

TEST(DatabaseComments, TheExampleWarningAndTheHeaderSurviveAWriteBack) {
  const std::string dir = Dir("comments");
  for (const std::string& file : {kExample, kMariner}) {
    const std::string path = dir + "/" + fs::path(file).filename().string();
    fs::copy_file(testing::SourcePath(file), path);
    WriteDatabase(ReadDatabase(path), path, /*keep_backup=*/true);
    const std::string written = ReadFile(path);
    const std::string original = ReadFile(path + ".bak");
    if (file == kExample) {
      EXPECT_CONTAINS(written, "<!-- EXAMPLE ONLY: a fictitious 150 m single-screw cargo ship");
      EXPECT_CONTAINS(written, "neither describes a real ship. Do not use for design.");
    } else {
      EXPECT_CONTAINS(written, "<!-- Mariner class cargo ship. Built from the derivatives of Chislett & Strom-Tejsen (1965)");
    }
    // The comment stands where it stood: before the root element.
    EXPECT_LT(written.find("<!--"), written.find("<shipfit_database"));
    EXPECT_EQ(written, original) << file << ": the shipped files are in the canonical layout";
  }
}

TEST(DatabaseComments, EveryShippedDatabaseKeepsItsCommentsAndValues) {
  int files = 0;
  for (const auto& entry : fs::directory_iterator(testing::SourcePath("coefficients"))) {
    if (entry.path().extension() != ".xml") continue;
    ++files;
    const std::string text = ReadFile(entry.path().string());
    const Database db = ParseDatabase(text, entry.path().string());
    const std::string xml = DatabaseToXml(db);
    auto count = [](const std::string& s) {
      std::size_t n = 0;
      for (auto at = s.find("<!--"); at != std::string::npos; at = s.find("<!--", at + 4)) ++n;
      return n;
    };
    EXPECT_EQ(count(xml), count(text)) << entry.path();
    EXPECT_EQ(DatabaseToXml(ParseDatabase(xml, "again")), xml) << entry.path();
  }
  EXPECT_GE(files, 2);
}

TEST(DatabaseComments, CommentsInsideAreKeptWithTheElementTheyPrecede) {
  std::string text = Mariner("<coefficient name=\"Yv\"", "<!-- checked 2026-01-05 -->\n<coefficient name=\"Yv\"");
  text.replace(text.find("<particular name=\"U0\""), 0, "<!-- trial speed -->");
  text.replace(text.find("</coefficient_set>"), 0, "<!-- end of the set -->");
  text.replace(text.find("</ship>"), 0, "<!-- end of the ship -->");
  text.replace(text.find("</particulars>"), 0, "<!-- more later -->");
  text += "<!-- after the root -->\n";
  const Database db = ParseDatabase(text, "c.xml");
  const Ship& ship = db.ships[0];
  ASSERT_EQ(ship.sets[0].Find("Yv")->comments.size(), 1u);
  EXPECT_EQ(ship.sets[0].Find("Yv")->comments[0], " checked 2026-01-05 ");
  EXPECT_EQ(ship.FindParticular("U0")->comments, std::vector<std::string>{" trial speed "});
  EXPECT_EQ(ship.sets[0].trailing_comments, std::vector<std::string>{" end of the set "});
  EXPECT_EQ(ship.trailing_comments, std::vector<std::string>{" end of the ship "});
  EXPECT_EQ(ship.particulars_trailing_comments, std::vector<std::string>{" more later "});
  EXPECT_EQ(db.end_comments, std::vector<std::string>{" after the root "});
  const std::string xml = DatabaseToXml(db);
  EXPECT_LT(xml.find("<!-- checked 2026-01-05 -->"), xml.find("<coefficient name=\"Yv\""));
  EXPECT_GT(xml.find("<!-- checked 2026-01-05 -->"), xml.find("<coefficient name=\"Nvdot\""));
  EXPECT_EQ(DatabaseToXml(ParseDatabase(xml, "again")), xml);
}

// ---- characters ----------------------------------------------------------------------------------

TEST(DatabaseCharacters, AControlCharacterReferenceIsRefusedWithItsLine) {
  const std::string text = Mariner("source=\"Chislett and Strom-Tejsen 1965\"", "source=\"Chislett&#1;\"");
  const std::string error = ParseError(text);
  EXPECT_CONTAINS(error, "bad.xml:" + std::to_string(LineOf(text, "&#1;")) + ": <coefficient>");
  EXPECT_CONTAINS(error, "U+0001 (a control character) is not allowed in XML 1.0");
  EXPECT_CONTAINS(ParseError(Mariner("<source>Chislett,", "<source>&#x1F;Chislett,")), "U+001F");
  EXPECT_CONTAINS(ParseError(Mariner("<source>Chislett,", "<source>&#xFFFE;Chislett,")), "U+FFFE");
}

TEST(DatabaseCharacters, RawControlBytesAndBadUtf8AreRefusedWithTheirLine) {
  const std::string raw = Mariner("Chislett and Strom-Tejsen 1965\"/>", "Chislett\x01\"/>");
  EXPECT_CONTAINS(ParseError(raw), "bad.xml:" + std::to_string(LineOf(raw, "\x01")) + ": the character U+0001");
  const std::string utf8 = Mariner("Chislett and Strom-Tejsen 1965\"/>", "Chislett\xC3\x28\"/>");
  EXPECT_CONTAINS(ParseError(utf8), "invalid UTF-8 (byte 0xC3)");
  EXPECT_CONTAINS(ParseError(Mariner("<source>", "<source>\xED\xA0\x80")), "U+D800");  // a surrogate
}

TEST(DatabaseCharacters, TabsAndLineBreaksInAttributesReadBackUnchanged) {
  Database db = ReadDatabase(testing::SourcePath(kMariner));
  db.ships[0].sets[0].Find("Yv")->source = "line one\nline two\tand a tab\r";
  db.ships[0].source = "text with a CR\r and \"quotes\" & <angles>";
  const std::string xml = DatabaseToXml(db);
  EXPECT_CONTAINS(xml, "line one&#10;line two&#9;and a tab&#13;");
  const Database back = ParseDatabase(xml, "back.xml");
  EXPECT_EQ(back.ships[0].sets[0].Find("Yv")->source, "line one\nline two\tand a tab\r");
  EXPECT_EQ(back.ships[0].source, "text with a CR\r and \"quotes\" & <angles>");
}

TEST(DatabaseCharacters, AControlCharacterInMemoryIsNeverWritten) {
  const std::string dir = Dir("control_write");
  const std::string path = dir + "/db.xml";
  fs::copy_file(testing::SourcePath(kMariner), path);
  Database db = ReadDatabase(path);
  db.ships[0].sets[0].Find("Yv")->source = std::string("bell\x07");
  try {
    WriteDatabase(db, path, true);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_CONTAINS(e.what(), "(about to be written)");
    EXPECT_CONTAINS(e.what(), "U+0007");
  }
  EXPECT_EQ(ReadFile(path), ReadFile(testing::SourcePath(kMariner)));
  EXPECT_EQ(Names(dir), std::set<std::string>{"db.xml"});
}

TEST(DatabaseEncoding, AByteOrderMarkIsSkippedAndUtf16IsNamed) {
  const Database db = ParseDatabase("\xEF\xBB\xBF" + Mariner(), "bom.xml");
  EXPECT_EQ(db.ships[0].id, "mariner");
  EXPECT_EQ(DatabaseToXml(db).rfind("<?xml", 0), 0u);  // written without the mark
  EXPECT_CONTAINS(ParseError("\xFF\xFE<\0?\0x\0m\0l\0"), "UTF-16 or UTF-32 encoded; shipfit reads UTF-8");
}

TEST(DatabaseEncoding, CrOnlyAndCrLfLineEndsAreReadWithTheRightLineNumbers) {
  for (const std::string& eol : {std::string("\r"), std::string("\r\n")}) {
    std::string text = Mariner("name=\"Yvvr\"", "name=\"Yvqr\"");
    const int line = LineOf(text, "Yvqr");
    std::string converted;
    for (char c : text) converted += c == '\n' ? eol : std::string(1, c);
    EXPECT_CONTAINS(ParseError(converted), "bad.xml:" + std::to_string(line) + ": <coefficient>");
    const Database db = ParseDatabase(Mariner(), "ok.xml");
    std::string good;
    for (char c : Mariner()) good += c == '\n' ? eol : std::string(1, c);
    EXPECT_EQ(DatabaseToXml(ParseDatabase(good, "eol.xml")), DatabaseToXml(db));
  }
}

// ---- numbers and limits ----------------------------------------------------------------------------

TEST(DatabaseNumbers, HexadecimalValuesAreRefusedNamingTheCoefficient) {
  for (const std::string& hex : {"0x10", "-0x1.8p-7", "0X1P-3"}) {
    const std::string error = ParseError(Mariner("value=\"-1160e-5\"", "value=\"" + hex + "\""));
    EXPECT_CONTAINS(error, "coefficient Yv: value '" + hex + "' is not a finite number");
    EXPECT_CONTAINS(error, "hexadecimal is not accepted");
  }
  EXPECT_CONTAINS(ParseError(Mariner("value=\"160.93\"", "value=\"0xA0\"")), "particular L: value '0xA0'");
  EXPECT_CONTAINS(ParseError(Mariner("value=\"-1160e-5\"", "value=\"-1160e-5\" std_error=\"0x1\"")),
                  "coefficient Yv std_error: value '0x1'");
  EXPECT_CONTAINS(ParseError(Mariner("value=\"-1160e-5\"", "value=\"infinity\"")), "not a finite number");
}

TEST(DatabaseNumbers, ImplausibleLengthAndSpeedAreRefused) {
  const std::string text = Mariner("value=\"7.7175\"", "value=\"1e200\"");
  EXPECT_CONTAINS(ParseError(text), "bad.xml:" + std::to_string(LineOf(text, "1e200")) +
                                        ": <particular>: ship 'mariner': particular U0 = 1e200 m/s is out of range "
                                        "(0, 100] m/s");
  EXPECT_CONTAINS(ParseError(Mariner("value=\"160.93\"", "value=\"1e5\"")), "particular L = 1e5 m is out of range");
  EXPECT_CONTAINS(ParseError(Mariner("value=\"7.7175\"", "value=\"-1\"")), "particular U0 must be positive");
}

TEST(DatabaseLimits, LargeFilesAndDevicesEndQuicklyWithAnError) {
  const auto start = std::chrono::steady_clock::now();
  try {
    ReadDatabase("/dev/zero");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_CONTAINS(e.what(), "/dev/zero: cannot read a character device");
  }
  EXPECT_CONTAINS(ParseError(std::string(kMaxDatabaseBytes + 1, ' ')), "larger than 64 MiB");
  const std::string dir = Dir("large");
  {
    std::ofstream big(dir + "/big.xml", std::ios::binary);
    big << Mariner();
    big.seekp(static_cast<std::streamoff>(kMaxDatabaseBytes));
    big << ' ';
  }
  try {
    ReadDatabase(dir + "/big.xml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_CONTAINS(e.what(), "big.xml: the file is larger than 64 MiB");
  }
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
  EXPECT_CONTAINS(ParseError(std::string(600, '<').insert(0, "<shipfit_database>")), "malformed XML");
}

// ---- write-back ------------------------------------------------------------------------------------

TEST(DatabaseWrite, AFailedWriteLeavesTheFileAndTheBackupUnchanged) {
  const std::string dir = Dir("write_fail");
  const std::string path = dir + "/db.xml";
  fs::copy_file(testing::SourcePath(kMariner), path);
  WriteDatabase(ReadDatabase(path), path, true);
  const std::string before = ReadFile(path), backup = ReadFile(path + ".bak");
  Database db = ReadDatabase(path);
  db.ships[0].sets[0].Find("Yv")->quantity = Quantity{"0x10", 16.0};  // refused when parsed back
  EXPECT_THROW(WriteDatabase(db, path, true), InputError);
  fs::create_directories(dir + "/sub");
  EXPECT_THROW(WriteDatabase(ReadDatabase(path), dir + "/sub", true), InputError);  // a folder
  EXPECT_THROW(WriteDatabase(ReadDatabase(path), dir + "/missing/db.xml", true), InputError);
  EXPECT_EQ(ReadFile(path), before);
  EXPECT_EQ(ReadFile(path + ".bak"), backup);
  EXPECT_EQ(Names(dir), (std::set<std::string>{"db.xml", "db.xml.bak", "sub"}));
}

// Two processes each fit "their" coefficient into one database in place, under a FileLock held
// from the read to the write: both updates survive, and the backup is the file before the last
// write (not the original, which the first write's backup held).
TEST(DatabaseWrite, TwoConcurrentInPlaceWritersKeepBothUpdates) {
  const std::string dir = Dir("concurrent");
  const std::string path = dir + "/db.xml";
  fs::copy_file(testing::SourcePath(kMariner), path);
  const std::vector<std::string> names = {"Yv", "Nr"};
  std::vector<pid_t> children;
  for (const std::string& name : names) {
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      try {
        FileLock lock(path);
        Database db = ReadDatabase(path);
        std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the fit
        Coefficient* c = db.ships[0].sets[0].Find(name);
        c->quantity = Quantity::FromValue(c->value() * 1.1);
        c->provenance = Provenance::kFitted;
        WriteDatabase(db, path, /*keep_backup=*/true);
      } catch (const std::exception&) {
        ::_exit(1);
      }
      ::_exit(0);
    }
    children.push_back(child);
  }
  for (pid_t child : children) {
    int status = 0;
    ::waitpid(child, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  }
  const Database db = ReadDatabase(path);
  const Database original = ReadDatabase(testing::SourcePath(kMariner));
  for (const std::string& name : names) {
    EXPECT_EQ(db.ships[0].sets[0].Find(name)->provenance, Provenance::kFitted) << name << ": update lost";
    EXPECT_DOUBLE_EQ(db.ships[0].sets[0].Find(name)->value(), original.ships[0].sets[0].Find(name)->value() * 1.1);
  }
  const Database backup = ReadDatabase(path + ".bak");
  int fitted = 0;
  for (const std::string& name : names) fitted += backup.ships[0].sets[0].Find(name)->provenance == Provenance::kFitted;
  EXPECT_EQ(fitted, 1);
  EXPECT_EQ(Names(dir), (std::set<std::string>{"db.xml", "db.xml.bak"}));
}

}  // namespace
}  // namespace shipfit
