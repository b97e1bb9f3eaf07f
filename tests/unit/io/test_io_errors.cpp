// Bad inputs: each gives an InputError naming the file and the problem; a
// failed write leaves no file; garbage never crashes a reader.
#include <random>
#include <sstream>

#include "algorithms/core/atomic_file.h"
#include "algorithms/io/cloud_io.h"
#include "io_test_util.h"

namespace wb::test {
namespace {

#define EXPECT_CONTAINS(text, part) EXPECT_NE(std::string(text).find(part), std::string::npos) << (text)

const char* const kPcdHeader16 =
    "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z intensity\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\n"
    "WIDTH 1000\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 1000\nDATA binary\n";

TEST(CloudIoErrors, MissingEmptyDirectoryAndUnknownExtension) {
  ScratchDir dir;
  const std::string missing = dir.file("nope.pcd");
  auto m = inputErrorOf([&] { readCloud(missing); });
  EXPECT_CONTAINS(m, missing);
  EXPECT_CONTAINS(m, "cannot open");

  for (const char* name : {"empty.pcd", "empty.ply", "empty.xyz", "empty.csv"}) {
    writeBytes(dir.file(name), "");
    m = inputErrorOf([&] { readCloud(dir.file(name)); });
    EXPECT_CONTAINS(m, dir.file(name));
    EXPECT_CONTAINS(m, "empty");
  }

  std::filesystem::create_directory(dir.file("folder.pcd"));
  m = inputErrorOf([&] { readCloud(dir.file("folder.pcd")); });
  EXPECT_CONTAINS(m, "directory");

  writeBytes(dir.file("scan.las"), "LASF");
  m = inputErrorOf([&] { readCloud(dir.file("scan.las")); });
  EXPECT_CONTAINS(m, "scan.las");
  EXPECT_CONTAINS(m, "'.las'");
  for (const char* known : {".pcd", ".ply", ".xyz", ".asc", ".csv", ".pts", ".txt"}) EXPECT_CONTAINS(m, known);
  m = inputErrorOf([&] { readCloud(dir.file("noextension")); });
  EXPECT_CONTAINS(m, "no file extension");
  CloudReadOptions o;
  o.format = "e57";
  EXPECT_CONTAINS(inputErrorOf([&] { readCloud(dir.file("scan.las"), o); }), "'e57'");
}

TEST(CloudIoErrors, TruncatedBinaryPcdSaysHowMuchIsMissing) {
  const std::string header = kPcdHeader16;
  const std::string bytes = header + std::string(9000, '\0');
  const std::string expected =
      "scan.pcd: truncated: header says 1000 points of 16 bytes (16000 bytes) but only 9000 "
      "bytes follow the header at byte offset " +
      std::to_string(header.size());
  EXPECT_EQ(inputErrorOf([&] { parsePcd(bytes, "scan.pcd"); }), expected);

  ScratchDir dir;
  writeBytes(dir.file("scan.pcd"), bytes);
  EXPECT_EQ(inputErrorOf([&] { readCloud(dir.file("scan.pcd")); }),
            dir.file("scan.pcd") + expected.substr(std::string("scan.pcd").size()));
}

TEST(CloudIoErrors, TruncatedAndCorruptCompressedPcd) {
  Cloud c = makeCloud(true, true, true);
  std::ostringstream out;
  writePcd(c, out, PcdEncoding::BinaryCompressed);
  const std::string good = out.str();
  const std::size_t dataAt = good.find("DATA binary_compressed\n") + std::strlen("DATA binary_compressed\n");
  auto m = inputErrorOf([&] { parsePcd(good.substr(0, good.size() - 5), "c.pcd"); });
  EXPECT_CONTAINS(m, "c.pcd: truncated");
  EXPECT_CONTAINS(m, "byte offset " + std::to_string(dataAt + 8));
  m = inputErrorOf([&] { parsePcd(good.substr(0, dataAt + 3), "c.pcd"); });
  EXPECT_CONTAINS(m, "truncated");
  // The uncompressed size does not match the header.
  std::string wrongSize = good;
  wrongSize[dataAt + 4] ^= 0x10;
  EXPECT_CONTAINS(inputErrorOf([&] { parsePcd(wrongSize, "c.pcd"); }), "need");
  // Corrupt LZF stream: every single-byte change is an error or a (wrong but) safe cloud, never a crash.
  for (std::size_t k = dataAt + 8; k < good.size(); ++k) {
    std::string bad = good;
    bad[k] = char(bad[k] ^ 0xa5);
    try {
      parsePcd(bad, "c.pcd");
    } catch (const InputError& e) {
      EXPECT_CONTAINS(e.what(), "c.pcd: ");
    }
  }
}

TEST(CloudIoErrors, TruncatedAsciiPcdAndBadValues) {
  const std::string head =
      "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 3\nHEIGHT 1\n"
      "POINTS 3\nDATA ascii\n";
  auto m = inputErrorOf([&] { parsePcd(head + "1 2 3\n4 5 6\n", "a.pcd"); });
  EXPECT_CONTAINS(m, "a.pcd: truncated: header says 3 points but only 2 data lines follow");
  m = inputErrorOf([&] { parsePcd(head + "1 2 3\n4 5\n7 8 9\n", "a.pcd"); });
  EXPECT_CONTAINS(m, "a.pcd: line 11: expected 3 values");
  m = inputErrorOf([&] { parsePcd(head + "1 2 3\n4 five 6\n7 8 9\n", "a.pcd"); });
  EXPECT_CONTAINS(m, "line 11: value 'five' of field 'y' is not a number");
}

TEST(CloudIoErrors, MalformedPcdHeaderLinesNamed) {
  const std::string ok = "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nPOINTS 1\nDATA ascii\n1 2 3\n";
  EXPECT_EQ(parsePcd(ok, "ok.pcd")->size(), 1u);
  struct Case {
    std::string text, part;
  };
  const Case cases[] = {
      {"FIELDS x y z\nSIZE 4 4\nTYPE F F F\nWIDTH 1\nDATA ascii\n1 2 3\n",
       "SIZE on line 2 has 2 values but FIELDS on line 1 names 3"},
      {"FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH one\nDATA ascii\n",
       "line 4: WIDTH value 'one' is not a whole number"},
      {"FIELDS x y z\nSIZE 4 4 4\nTYPE F F X\nWIDTH 1\nDATA ascii\n", "line 3: TYPE value 'X' is not F, U or I"},
      {"FIELDS x y z\nSIZE 4 4 3\nTYPE F F F\nWIDTH 1\nDATA ascii\n", "field 'z' has TYPE F with SIZE 3"},
      {"FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nCOLOUR red\nDATA ascii\n",
       "line 5: unknown header keyword 'COLOUR'"},
      {"FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 2\nHEIGHT 2\nPOINTS 3\nDATA ascii\n",
       "POINTS 3 (line 6) but WIDTH x HEIGHT = 2 x 2 = 4"},
      {"FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nDATA text\n",
       "line 5: DATA must be ascii, binary or binary_compressed"},
      {"FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\n", "no DATA line"},
      {"FIELDS a b c\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nDATA ascii\n1 2 3\n", "FIELDS (a b c) lacks x, y and z"},
      {"FIELDS x y z\nSIZE 4 4 4\nWIDTH 1\nDATA ascii\n1 2 3\n", "no TYPE line"},
      {"FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 0 1\nWIDTH 1\nDATA ascii\n", "line 4: COUNT value '0'"},
      {"\x89PNG\r\n\x1a\n", "line 1: unknown header keyword '\\x89PNG'"},
  };
  for (const Case& c : cases) {
    const std::string m = inputErrorOf([&] { parsePcd(c.text, "h.pcd"); });
    EXPECT_CONTAINS(m, "h.pcd: ");
    EXPECT_CONTAINS(m, c.part);
  }
}

TEST(CloudIoErrors, PlyProblems) {
  const std::string head =
      "ply\nformat binary_little_endian 1.0\nelement vertex 100\nproperty float x\n"
      "property float y\nproperty float z\nend_header\n";
  auto m = inputErrorOf([&] { parsePly(head + std::string(1000, '\0'), "v.ply"); });
  EXPECT_EQ(m,
            "v.ply: truncated: header says 100 vertices of 12 bytes (1200 bytes) but only 1000 bytes follow "
            "at byte offset " +
                std::to_string(head.size()) + " (just after the header)");
  EXPECT_CONTAINS(inputErrorOf([&] { parsePly("plx\n", "v.ply"); }), "line 1: not a PLY file");
  EXPECT_CONTAINS(
      inputErrorOf([&] { parsePly("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n", "v.ply"); }),
      "no end_header");
  EXPECT_CONTAINS(inputErrorOf([&] {
                    parsePly("ply\nformat ascii 1.0\nelement vertex 1\nproperty real x\nend_header\n", "v.ply");
                  }),
                  "line 4: unknown property type 'real'");
  EXPECT_CONTAINS(inputErrorOf([&] {
                    parsePly(
                        "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                        "end_header\n1 2\n",
                        "v.ply");
                  }),
                  "has no x, y and z");
  EXPECT_CONTAINS(inputErrorOf([&] { parsePly("ply\nformat ascii 1.0\nelement face 0\nend_header\n", "v.ply"); }),
                  "no vertex element");
  const std::string ascii =
      "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
      "property float z\nend_header\n";
  EXPECT_CONTAINS(inputErrorOf([&] { parsePly(ascii + "1 2 3\n4 5\n", "v.ply"); }),
                  "line 9: vertex line has 2 values, too few");
  EXPECT_CONTAINS(inputErrorOf([&] { parsePly(ascii + "1 2 3\n", "v.ply"); }),
                  "truncated: header says 2 vertices (line 3) but only 1 lines");
  EXPECT_CONTAINS(inputErrorOf([&] { parsePly(ascii + "1 2 3\n4 x 6\n", "v.ply"); }),
                  "line 9: value 'x' of property 'y' is not a number");
}

TEST(CloudIoErrors, TextProblemsNameLineAndText) {
  auto m = inputErrorOf([&] { parseTextCloud("1 2 3\n4 5 6\n7 8\n", "t.xyz"); });
  EXPECT_CONTAINS(m, "t.xyz: line 3: expected 3 columns");
  EXPECT_CONTAINS(m, "found 2: '7 8'");
  m = inputErrorOf([&] { parseTextCloud("x,y,z\n1,2,3\n4,b,6\n", "t.csv"); });
  EXPECT_CONTAINS(m, "t.csv: line 3, column 2: 'b' is not a number, in '4,b,6'");
  m = inputErrorOf([&] { parseTextCloud("1 2 3 4 5\n", "t.txt"); });
  EXPECT_CONTAINS(m, "line 1: 5 columns");
  EXPECT_CONTAINS(m, "give the column order");
  m = inputErrorOf([&] { parseTextCloud("1 2 3 4 300 5 6\n", "t.pts"); });
  EXPECT_CONTAINS(m, "line 1, column 5: colour value '300' is not a whole number from 0 to 255");
  m = inputErrorOf([&] { parseTextCloud("Scan of part 7\n1 2 3\n", "t.txt"); });
  EXPECT_CONTAINS(m, "line 1: expected numbers or a header row naming x, y and z, found 'Scan of part 7'");
  m = inputErrorOf([&] { parseTextCloud("x y z\n1 2 3 4\n", "t.txt"); });
  EXPECT_CONTAINS(m, "line 2: expected 3 columns (as the header row on line 1 names), found 4");
  CloudReadOptions o;
  o.columns = "x,y,height";
  m = inputErrorOf([&] { parseTextCloud("1 2 3\n", "t.txt", o); });
  EXPECT_CONTAINS(m, "unknown column 'height'");
  o.columns = "x,y";
  EXPECT_CONTAINS(inputErrorOf([&] { parseTextCloud("1 2 3\n", "t.txt", o); }), "must name x, y and z");
  EXPECT_CONTAINS(inputErrorOf([&] { parseTextCloud("x y y z\n", "t.txt"); }), "column y appears twice");
  EXPECT_CONTAINS(inputErrorOf([&] { parseTextCloud("# only a comment\n\n", "t.txt"); }), "no points");
  EXPECT_CONTAINS(inputErrorOf([&] { parseTextCloud("", "t.txt"); }), "t.txt: file is empty");
  // A line beyond 1 MiB (a file without line breaks: 100 MB of "1 " took 12 s and 1.2 GB to be refused) is refused
  // before it is split; one of exactly 1 MiB is read (issue 20 §3). Also in a PCD or PLY header.
  const std::string big = "1 2 3\n" + std::string((std::size_t(1) << 20) + 10, ' ') + "4 5 6\n";
  EXPECT_CONTAINS(inputErrorOf([&] { parseTextCloud(big, "t.xyz"); }),
                  "t.xyz: line 2 is longer than 1 MiB: not a text cloud or header");
  const std::string longest = "1 2 3\n4 5 6" + std::string((std::size_t(1) << 20) - 5, ' ') + "\n";
  EXPECT_EQ(parseTextCloud(longest, "t.xyz")->size(), 2u);
  EXPECT_CONTAINS(
      inputErrorOf([&] { parsePly("ply\nformat ascii 1.0\ncomment " + std::string(2 << 20, 'a'), "h.ply"); }),
      "h.ply: line 3 is longer than 1 MiB");
}

TEST(CloudIoErrors, FailedWritesLeaveNoFile) {
  ScratchDir dir;
  const Cloud c = makeCloud(true, true, true);
  const std::string inMissingDir = dir.file("no/such/dir/out.pcd");
  auto m = inputErrorOf([&] { writePcd(c, inMissingDir); });
  EXPECT_CONTAINS(m, inMissingDir);
  m = inputErrorOf([&] { writePly(c, dir.file("no/out.ply")); });
  EXPECT_CONTAINS(m, dir.file("no/out.ply"));
  EXPECT_TRUE(dir.entries().empty());

  // The target is a directory: the temporary file is written, the rename fails, and it is removed.
  std::filesystem::create_directory(dir.file("taken.pcd"));
  m = inputErrorOf([&] { writeCloud(c, dir.file("taken.pcd")); });
  EXPECT_CONTAINS(m, dir.file("taken.pcd"));
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"taken.pcd"});

  m = inputErrorOf([&] { writeCloud(c, dir.file("out.xyz")); });
  EXPECT_CONTAINS(m, "out.xyz");
  EXPECT_CONTAINS(m, ".pcd, .ply");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"taken.pcd"});
}

// A small in-test fuzzer: mutations of valid files of every format must give a
// cloud or an InputError, never a crash or another exception.
TEST(CloudIoErrors, MutatedFilesNeverCrash) {
  const Cloud c = makeCloud(true, true, true);
  std::vector<std::pair<std::string, std::string>> seeds;
  for (const auto enc : {PcdEncoding::Ascii, PcdEncoding::Binary, PcdEncoding::BinaryCompressed}) {
    std::ostringstream o;
    writePcd(c, o, enc);
    seeds.emplace_back("m.pcd", o.str());
  }
  for (const bool binary : {true, false}) {
    std::ostringstream o;
    writePly(c, o, binary);
    seeds.emplace_back("m.ply", o.str());
  }
  seeds.emplace_back("m.pts", "2\n1 2 3 4 5 6 7\n1 2 3 4 5 6 7\n");
  seeds.emplace_back("m.csv", "x,y,z,r,g,b\n1,2,3,4,5,6\n");
  std::mt19937 rng(11);
  const char interesting[] = {'\0', '\n', ' ', ',', ';', '-', '9', 'e', '.', '\xff', '#'};
  int accepted = 0;
  for (int round = 0; round < 3000; ++round) {
    const auto& [name, seed] = seeds[std::size_t(round) % seeds.size()];
    std::string s = seed;
    const int edits = 1 + int(rng() % 4);
    for (int e = 0; e < edits && !s.empty(); ++e) {
      const std::size_t at = rng() % s.size();
      switch (rng() % 4) {
        case 0:
          s[at] = char(rng());
          break;
        case 1:
          s[at] = interesting[rng() % sizeof interesting];
          break;
        case 2:
          s.erase(at, 1 + rng() % 8);
          break;
        default:
          s.resize(at);
          break;
      }
    }
    try {
      const auto cloud = parseCloud(s, name);
      cloud->checkConsistent();
      ++accepted;
    } catch (const InputError&) {
    }
  }
  EXPECT_GT(accepted, 0);
}

}  // namespace
}  // namespace wb::test
