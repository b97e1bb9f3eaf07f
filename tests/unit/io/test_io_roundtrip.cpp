// Every writer encoding read back by our readers gives exactly the cloud that
// was written; LZF round trips on its own.
#include <random>
#include <sstream>

#include "algorithms/io/cloud_io.h"
#include "algorithms/io/lzf.h"
#include "io_test_util.h"

namespace wb::test {
namespace {

struct Layout {
  bool intensity, rgb, normals;
  std::string name() const {
    return std::string("xyz") + (intensity ? "+i" : "") + (rgb ? "+rgb" : "") + (normals ? "+n" : "");
  }
};
const Layout kLayouts[] = {{false, false, false}, {true, false, false}, {false, true, false},
                           {false, false, true},  {true, true, false},  {true, true, true}};

TEST(CloudIoRoundTrip, PcdEveryEncodingThroughFiles) {
  ScratchDir dir;
  for (const Layout& l : kLayouts) {
    const Cloud c = makeCloud(l.intensity, l.rgb, l.normals);
    for (const auto enc : {PcdEncoding::Ascii, PcdEncoding::Binary, PcdEncoding::BinaryCompressed}) {
      const std::string path = dir.file("c.pcd");
      writePcd(c, path, enc);
      const auto back = readCloud(path, exactReadOptions());
      expectSameCloud(c, *back, l.name() + " pcd encoding " + std::to_string(int(enc)));
      EXPECT_EQ(back->source, path);
    }
  }
}

TEST(CloudIoRoundTrip, PlyBinaryAndAsciiThroughFiles) {
  ScratchDir dir;
  for (const Layout& l : kLayouts) {
    const Cloud c = makeCloud(l.intensity, l.rgb, l.normals);
    for (const bool binary : {true, false}) {
      const std::string path = dir.file("c.ply");
      writePly(c, path, binary);
      expectSameCloud(c, *readCloud(path, exactReadOptions()), l.name() + (binary ? " ply binary" : " ply ascii"));
    }
  }
}

// What a recipe found (issue 20 §7): PCL's label field and a distance field,
// in every encoding, beside the other fields; a PCL-style label field of
// another type (float) is read as whole numbers.
TEST(CloudIoRoundTrip, LabelAndDistanceFields) {
  ScratchDir dir;
  Cloud c = makeCloud(true, true, false);
  c.label = {0u, 1u, 2u, 7u, 4294967295u, 3u};
  c.distance = {0.0f, -0.125f, 0.0625f, 12.5f, -3e-4f, 1e-6f};
  for (const auto enc : {PcdEncoding::Ascii, PcdEncoding::Binary, PcdEncoding::BinaryCompressed}) {
    const std::string path = dir.file("l.pcd");
    writePcd(c, path, enc);
    const auto back = readCloud(path, exactReadOptions());
    expectSameCloud(c, *back, "pcd encoding " + std::to_string(int(enc)));
    EXPECT_EQ(back->fieldNames(),
              (std::vector<std::string>{"x", "y", "z", "intensity", "r", "g", "b", "label", "distance"}));
  }
  for (const bool binary : {true, false}) {
    const std::string path = dir.file("l.ply");
    writePly(c, path, binary);
    expectSameCloud(c, *readCloud(path, exactReadOptions()), binary ? "ply binary" : "ply ascii");
  }
  writeBytes(dir.file("f.pcd"),
             "VERSION 0.7\nFIELDS x y z label\nSIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\nWIDTH 3\nHEIGHT 1\n"
             "POINTS 3\nDATA ascii\n0 0 0 2\n1 0 0 -1\n2 0 0 3.6\n");
  EXPECT_EQ(readCloud(dir.file("f.pcd"))->label, (std::vector<std::uint32_t>{2u, 0u, 4u}));
}

TEST(CloudIoRoundTrip, WriteCloudPicksTheFormatByExtension) {
  ScratchDir dir;
  const Cloud c = makeCloud(true, true, true);
  writeCloud(c, dir.file("a.PCD"));
  writeCloud(c, dir.file("b.ply"));
  expectSameCloud(c, *readCloud(dir.file("a.PCD"), exactReadOptions()), "a.PCD");
  expectSameCloud(c, *readCloud(dir.file("b.ply"), exactReadOptions()), "b.ply");
  std::ifstream pcd(dir.file("a.PCD"));
  std::string header((std::istreambuf_iterator<char>(pcd)), {});
  EXPECT_NE(header.find("\nDATA binary\n"), std::string::npos);
  EXPECT_NE(header.find("FIELDS x y z intensity rgb normal_x normal_y normal_z\n"), std::string::npos);
  EXPECT_NE(header.find("TYPE F F F F U F F F\n"), std::string::npos);
}

TEST(CloudIoRoundTrip, StreamsAndInMemoryParsers) {
  const Cloud c = makeCloud(true, true, true);
  for (const auto enc : {PcdEncoding::Ascii, PcdEncoding::Binary, PcdEncoding::BinaryCompressed}) {
    std::ostringstream out;
    writePcd(c, out, enc);
    expectSameCloud(c, *parsePcd(out.str(), "mem.pcd"), "parsePcd " + std::to_string(int(enc)));
    expectSameCloud(c, *parseCloud(out.str(), "mem.pcd", exactReadOptions()), "parseCloud " + std::to_string(int(enc)));
  }
  std::ostringstream ply;
  writePly(c, ply, true);
  expectSameCloud(c, *parsePly(ply.str(), "mem.ply"), "parsePly");
}

TEST(CloudIoRoundTrip, EmptyCloud) {
  ScratchDir dir;
  const Cloud empty;
  for (const auto enc : {PcdEncoding::Ascii, PcdEncoding::Binary, PcdEncoding::BinaryCompressed}) {
    writePcd(empty, dir.file("e.pcd"), enc);
    const auto back = readCloud(dir.file("e.pcd"));
    EXPECT_EQ(back->size(), 0u);
    EXPECT_EQ(back->dropped, 0u);
  }
  writePly(empty, dir.file("e.ply"));
  EXPECT_EQ(readCloud(dir.file("e.ply"))->size(), 0u);
}

// A scan-like cloud (a grid, so that columns repeat and LZF finds matches),
// large enough for several progress ticks and literal/match mixes.
TEST(CloudIoRoundTrip, LargerGridCloudCompressedIsSmallerAndExact) {
  Cloud c;
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> noise(0, 3);
  for (int i = 0; i < 300; ++i)
    for (int j = 0; j < 400; ++j) {
      c.points->push_back(P(i * 0.2f, j * 0.2f, 10.0f + 0.01f * noise(rng)));
      c.intensity.push_back(float(noise(rng)));
      c.rgb.push_back(0x808080u + std::uint32_t(noise(rng)));
    }
  std::ostringstream raw, packed;
  writePcd(c, raw, PcdEncoding::Binary);
  writePcd(c, packed, PcdEncoding::BinaryCompressed);
  EXPECT_LT(packed.str().size(), raw.str().size() / 2);
  expectSameCloud(c, *parsePcd(packed.str(), "grid.pcd"), "grid compressed");
  expectSameCloud(c, *parsePcd(raw.str(), "grid.pcd"), "grid binary");
}

TEST(Lzf, RoundTripsRandomRepetitiveAndEdgeInputs) {
  std::mt19937 rng(1);
  std::vector<std::string> inputs = {"", "a", "ab", "abc", "aaaa", std::string(100000, 'x'), std::string(300, '\0')};
  std::string random(70000, '\0');
  for (char& ch : random) ch = char(rng());
  inputs.push_back(random);
  std::string mixed;
  for (int k = 0; k < 2000; ++k) mixed += (k % 7 == 0) ? random.substr(std::size_t(k) * 13 % 60000, 40) : "pattern-";
  inputs.push_back(mixed);
  // Matches at the 8192-byte reach: a block repeated exactly that far apart.
  std::string far = random.substr(0, 8192) + random.substr(0, 300) + random.substr(0, 8193) + random.substr(0, 300);
  inputs.push_back(far);
  for (const auto& in : inputs) {
    const std::string packed = lzf::compress(reinterpret_cast<const std::uint8_t*>(in.data()), in.size());
    EXPECT_LE(packed.size(), in.size() + in.size() / 32 + 1);
    std::string out(in.size(), '\0');
    const auto r = lzf::decompress(reinterpret_cast<const std::uint8_t*>(packed.data()), packed.size(),
                                   reinterpret_cast<std::uint8_t*>(out.data()), out.size());
    ASSERT_TRUE(r.ok) << r.problem << " for input of " << in.size() << " bytes";
    EXPECT_EQ(r.written, in.size());
    EXPECT_TRUE(out == in) << "input of " << in.size() << " bytes";
  }
  EXPECT_LT(lzf::compress(reinterpret_cast<const std::uint8_t*>(inputs[5].data()), inputs[5].size()).size(), 2000u);
}

TEST(Lzf, DecodesHandMadeStreamAndRejectsBadOnes) {
  // "abc" as a literal, then a back reference of length 5 one byte... three bytes back: "abcabcab".
  const std::uint8_t good[] = {0x02, 'a', 'b', 'c', (3u << 5) | 0, 2};
  std::uint8_t out[16];
  auto r = lzf::decompress(good, sizeof good, out, sizeof out);
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(std::string(reinterpret_cast<char*>(out), r.written), "abcabcab");
  // Reference before the start of the output.
  const std::uint8_t before[] = {0x00, 'a', (1u << 5) | 0, 5};
  EXPECT_FALSE(lzf::decompress(before, sizeof before, out, sizeof out).ok);
  // Literal run longer than the input.
  const std::uint8_t cut[] = {0x10, 'a', 'b'};
  EXPECT_FALSE(lzf::decompress(cut, sizeof cut, out, sizeof out).ok);
  // More output than room.
  EXPECT_FALSE(lzf::decompress(good, sizeof good, out, 7).ok);
  // Random garbage never reads or writes out of bounds (ASan/UBSan in CI check that).
  std::mt19937 rng(3);
  for (int k = 0; k < 2000; ++k) {
    std::uint8_t junk[64];
    for (auto& b : junk) b = std::uint8_t(rng());
    lzf::decompress(junk, 1 + rng() % 64, out, sizeof out);
  }
}

}  // namespace
}  // namespace wb::test

namespace wb::test {
namespace {

// Records progress calls; cancels once asked to.
class RecordingProgress : public Progress {
 public:
  void setProgress(double f) override { fractions.push_back(f); }
  bool isCancelled() const override { return cancel; }
  std::vector<double> fractions;
  bool cancel = false;
};

TEST(CloudIoProgress, LargeLoadsReportProgressAndCanBeCancelled) {
  // 2.5 M points: progress is reported about every 1 M points.
  Cloud big;
  big.points->resize(2500000);
  for (std::size_t i = 0; i < big.size(); ++i) (*big.points)[i] = P(float(i), 1, 2);
  std::ostringstream pcd;
  writePcd(big, pcd, PcdEncoding::Binary);
  std::string text;
  for (int i = 0; i < 1100000; ++i) text += "1 2 3\n";

  for (int which = 0; which < 2; ++which) {
    const char* what = which == 0 ? "pcd" : "text";
    auto parse = [&](Progress& p) {
      return which == 0 ? parsePcd(pcd.str(), "big.pcd", p) : parseTextCloud(text, "big.xyz", {}, p);
    };
    RecordingProgress rec;
    EXPECT_EQ(parse(rec)->size(), which == 0 ? big.size() : 1100000u) << what;
    ASSERT_GE(rec.fractions.size(), 2u) << what;
    EXPECT_TRUE(std::is_sorted(rec.fractions.begin(), rec.fractions.end())) << what;
    EXPECT_GT(rec.fractions.front(), 0.0) << what;
    EXPECT_EQ(rec.fractions.back(), 1.0) << what;

    RecordingProgress cancelled;
    cancelled.cancel = true;
    EXPECT_THROW(parse(cancelled), Cancelled) << what;
  }
}

}  // namespace
}  // namespace wb::test
