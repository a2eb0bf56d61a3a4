// Time directories: VTK files and state written, read back bit for bit,
// replaced atomically, listed and indexed in the .pvd.
#include <gtest/gtest.h>
#include <unistd.h>
#include <vtkAbstractArray.h>
#include <vtkCellArray.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkXMLDataElement.h>
#include <vtkXMLDataParser.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>

#include "io/TimeDirectory.hpp"
#include "io/VtpFile.hpp"

namespace fs = std::filesystem;
using namespace Spume;

namespace {

class TimeDirectoryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    caseDir_ = fs::temp_directory_path() / ("spumeTimeDirectory-" + std::to_string(::getpid()) + "-" + info->name()) /
               "myCase";
    fs::remove_all(caseDir_.parent_path());
    fs::create_directories(caseDir_);
  }
  void TearDown() override { fs::remove_all(caseDir_.parent_path()); }
  fs::path caseDir_;
};

// Values whose bits a decimal or single-precision detour would change.
scalar awkward(std::mt19937_64& rng) {
  static const scalar special[] = {
      -0.0, 5e-324, 1e-310, std::numeric_limits<scalar>::max(), 0.1, 1.0 / 3.0, std::nextafter(1.0, 2.0)};
  const auto k = rng() % 10;
  if (k < 7) return special[k];
  scalar x;
  std::uint64_t bits = rng();
  std::memcpy(&x, &bits, sizeof x);
  return std::isfinite(x) ? x : 1.2345678901234567;
}

// Fluid and wall particles interleaved, an empty type between them, and one
// field of each of the four types.
ParticleSet makeParticles(std::size_t n, int dimension = 2) {
  ParticleSet ps(dimension);
  ps.setTypeNames({"fluid", "dummy", "wall"});
  ps.addField<Vec3>("U", Vec3::Zero());
  ps.addField<scalar>("p", 0.0);
  ps.addField<label>("bodyId", -1);
  ps.addField<globalId>("origin", 0);
  ps.resize(n);
  std::mt19937_64 rng(42);
  for (std::size_t i = 0; i < n; ++i) {
    ps.positions()[i] = Vec3(awkward(rng), awkward(rng), dimension == 3 ? awkward(rng) : 0.0);
    ps.ids()[i] = (globalId{1} << 40) + static_cast<globalId>(3 * i);
    ps.types()[i] = i % 3 == 1 ? 2 : 0;
    ps.field<Vec3>("U")[i] = Vec3(awkward(rng), awkward(rng), awkward(rng));
    ps.field<scalar>("p")[i] = awkward(rng);
    ps.field<label>("bodyId")[i] = static_cast<label>(rng());
    ps.field<globalId>("origin")[i] = static_cast<globalId>(rng());
  }
  return ps;
}

// The order a time directory gives back: sets in type order, file order within.
std::vector<std::size_t> typeOrder(const ParticleSet& ps) {
  std::vector<std::size_t> order;
  for (label t = 0; t < static_cast<label>(ps.typeNames().size()); ++t)
    for (std::size_t i = 0; i < ps.size(); ++i)
      if (ps.types()[i] == t) order.push_back(i);
  return order;
}

template <class T>
bool sameBits(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}
bool sameBits(const Vec3& a, const Vec3& b) { return std::memcmp(a.data(), b.data(), 3 * sizeof(scalar)) == 0; }

// Number of particles i of `read` whose field differs in any bit from
// particle order[i] of `written`.
template <class T>
std::size_t mismatches(const ParticleSet& written, const ParticleSet& read, const std::string& name,
                       const std::vector<std::size_t>& order) {
  const auto& a = written.field<T>(name);
  const auto& b = read.field<T>(name);
  std::size_t bad = 0;
  for (std::size_t i = 0; i < order.size(); ++i) bad += !sameBits(a[order[i]], b[i]);
  return bad;
}

template <class F>
std::string fatalMessage(F&& f) {
  try {
    f();
  } catch (const FatalError& e) {
    return e.what();
  }
  return "";
}

std::string fileText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

Dictionary someState() { return Dictionary::fromString("time 0.25;\nstep 17;\ndeltaT 0.001;\n"); }

vtkSmartPointer<vtkPolyData> readWithVtk(const fs::path& file) {
  auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkSmartPointer<vtkPolyData> out = reader->GetOutput();
  return out;
}

}  // namespace

TEST_F(TimeDirectoryTest, RoundTripIsBitForBit) {
  const auto ps = makeParticles(1000);
  const auto sets = writeTimeDirectory(caseDir_, "0.25", 0.25, ps, someState());
  EXPECT_EQ(sets, (std::vector<std::string>{"fluid", "wall"}));
  EXPECT_TRUE(fs::is_regular_file(caseDir_ / "0.25" / "fluid.vtp"));
  EXPECT_TRUE(fs::is_regular_file(caseDir_ / "0.25" / "wall.vtp"));
  EXPECT_FALSE(fs::exists(caseDir_ / "0.25" / "dummy.vtp"));

  Dictionary state;
  const auto back = readTimeDirectory(caseDir_ / "0.25", &state);
  EXPECT_EQ(back.dimension(), 2);
  EXPECT_EQ(back.typeNames(), ps.typeNames());
  ASSERT_EQ(back.size(), ps.size());
  EXPECT_EQ(back.fieldNames(), ps.fieldNames());
  const auto order = typeOrder(ps);
  EXPECT_EQ(mismatches<Vec3>(ps, back, "position", order), 0u);
  EXPECT_EQ(mismatches<Vec3>(ps, back, "U", order), 0u);
  EXPECT_EQ(mismatches<scalar>(ps, back, "p", order), 0u);
  EXPECT_EQ(mismatches<label>(ps, back, "bodyId", order), 0u);
  EXPECT_EQ(mismatches<globalId>(ps, back, "origin", order), 0u);
  EXPECT_EQ(mismatches<globalId>(ps, back, "id", order), 0u);
  EXPECT_EQ(mismatches<label>(ps, back, "type", order), 0u);

  EXPECT_EQ(state.get<label>("step"), 17);
  EXPECT_EQ(state.get<scalar>("time"), 0.25);
  EXPECT_EQ(state.get<label>("dimensions"), 2);
  EXPECT_EQ(state.get<std::vector<word>>("sets"), (std::vector<word>{"fluid", "wall"}));
  EXPECT_EQ(state.get<std::vector<word>>("typeNames"), (std::vector<word>{"fluid", "dummy", "wall"}));
}

TEST_F(TimeDirectoryTest, ContiguousThreeDimensionalSetRoundTrips) {
  // One type only: the writer hands VTK the field memory itself.
  auto ps = makeParticles(500, 3);
  for (auto& t : ps.types()) t = 2;
  EXPECT_EQ(writeTimeDirectory(caseDir_, "1", 1.0, ps, Dictionary()), std::vector<std::string>{"wall"});
  const auto back = readTimeDirectory(caseDir_ / "1");
  EXPECT_EQ(back.dimension(), 3);
  ASSERT_EQ(back.size(), ps.size());
  const auto order = typeOrder(ps);
  EXPECT_EQ(mismatches<Vec3>(ps, back, "position", order), 0u);
  EXPECT_EQ(mismatches<Vec3>(ps, back, "U", order), 0u);
  EXPECT_EQ(mismatches<globalId>(ps, back, "id", order), 0u);
}

TEST_F(TimeDirectoryTest, EmptyParticleSetWritesStateOnly) {
  ParticleSet ps(2);
  ps.setTypeNames({"fluid"});
  EXPECT_TRUE(writeTimeDirectory(caseDir_, "0", 0.0, ps, Dictionary()).empty());
  const auto back = readTimeDirectory(caseDir_ / "0");
  EXPECT_EQ(back.size(), 0u);
  EXPECT_EQ(back.typeNames(), std::vector<std::string>{"fluid"});
}

TEST_F(TimeDirectoryTest, FieldSelection) {
  const auto ps = makeParticles(100);
  writeTimeDirectory(caseDir_, "0.1", 0.1, ps, Dictionary(), {"p"});
  const auto back = readTimeDirectory(caseDir_ / "0.1");
  EXPECT_EQ(back.fieldNames(), (std::vector<std::string>{"id", "p", "position", "type"}));
  EXPECT_EQ(mismatches<scalar>(ps, back, "p", typeOrder(ps)), 0u);

  const auto message = fatalMessage([&] { writeTimeDirectory(caseDir_, "0.2", 0.2, ps, Dictionary(), {"rho"}); });
  EXPECT_NE(message.find("'rho'"), std::string::npos) << message;
  EXPECT_FALSE(fs::exists(caseDir_ / "0.2"));

  // A type name that cannot be a file name fails before anything is written.
  auto badType = ps;
  badType.setTypeNames({"fluid", "dummy", "walls/left"});
  const auto typeMessage = fatalMessage([&] { writeTimeDirectory(caseDir_, "0.3", 0.3, badType, Dictionary()); });
  EXPECT_NE(typeMessage.find("walls/left"), std::string::npos) << typeMessage;
  EXPECT_FALSE(fs::exists(caseDir_ / "0.3"));
  EXPECT_FALSE(fs::exists(caseDir_ / ".0.3.tmp"));
}

TEST_F(TimeDirectoryTest, VtpFilesAreWhatParaViewExpects) {
  const auto ps = makeParticles(300);
  writeTimeDirectory(caseDir_, "0.25", 0.25, ps, Dictionary());
  const auto file = caseDir_ / "0.25" / "fluid.vtp";

  const auto text = fileText(file);
  const auto header = text.substr(0, text.find("<AppendedData"));
  EXPECT_NE(header.find("header_type=\"UInt64\""), std::string::npos) << header;
  EXPECT_NE(header.find("format=\"appended\""), std::string::npos) << header;
  EXPECT_EQ(header.find("format=\"binary\""), std::string::npos) << header;
  EXPECT_EQ(header.find("compressor="), std::string::npos) << header;
  EXPECT_NE(text.find("<AppendedData encoding=\"raw\">"), std::string::npos);

  auto polyData = readWithVtk(file);
  const vtkIdType nFluid = 200;
  ASSERT_EQ(polyData->GetNumberOfPoints(), nFluid);
  EXPECT_EQ(polyData->GetPoints()->GetDataType(), VTK_DOUBLE);
  ASSERT_EQ(polyData->GetNumberOfVerts(), nFluid);
  EXPECT_EQ(polyData->GetCellType(0), VTK_VERTEX);
  EXPECT_EQ(polyData->GetCellType(nFluid - 1), VTK_VERTEX);
  EXPECT_EQ(polyData->GetVerts()->GetConnectivityArray()->GetComponent(nFluid - 1, 0), nFluid - 1);

  auto* timeValue = polyData->GetFieldData()->GetArray("TimeValue");
  ASSERT_NE(timeValue, nullptr);
  EXPECT_EQ(timeValue->GetDataType(), VTK_DOUBLE);
  EXPECT_EQ(timeValue->GetNumberOfTuples(), 1);
  EXPECT_EQ(timeValue->GetComponent(0, 0), 0.25);

  struct Expected {
    const char* name;
    int bytes;
    int components;
    bool integral;
  };
  auto* pointData = polyData->GetPointData();
  for (const auto& e : {Expected{"U", 8, 3, false}, Expected{"p", 8, 1, false}, Expected{"bodyId", 4, 1, true},
                        Expected{"origin", 8, 1, true}, Expected{"id", 8, 1, true}, Expected{"type", 4, 1, true}}) {
    auto* array = pointData->GetArray(e.name);
    ASSERT_NE(array, nullptr) << e.name;
    EXPECT_EQ(array->GetDataTypeSize(), e.bytes) << e.name;
    EXPECT_EQ(array->GetNumberOfComponents(), e.components) << e.name;
    EXPECT_EQ(array->GetDataType() == VTK_DOUBLE, !e.integral) << e.name;
    EXPECT_EQ(array->GetNumberOfTuples(), nFluid) << e.name;
  }
  EXPECT_EQ(pointData->GetArray("position"), nullptr);
  EXPECT_EQ(pointData->GetNumberOfArrays(), 6);
  // The first fluid particle is particle 0; its id needs all 64 bits.
  EXPECT_EQ(static_cast<globalId>(pointData->GetArray("id")->GetComponent(0, 0)), globalId{1} << 40);
  for (const auto* element :
       {"type=\"Int64\" Name=\"id\"", "type=\"Int32\" Name=\"type\"",
        "type=\"Float64\" Name=\"U\" NumberOfComponents=\"3\"", "type=\"Float64\" Name=\"p\"",
        "type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\"", "type=\"Float64\" Name=\"TimeValue\""})
    EXPECT_NE(header.find(element), std::string::npos) << element << "\n" << header;
}

TEST_F(TimeDirectoryTest, CompressedRoundTripIsBitForBit) {
  const auto ps = makeParticles(2000);
  const auto order = typeOrder(ps);
  for (const auto& [compression, compressor] : {std::pair{VtkCompression::zlib, "vtkZLibDataCompressor"},
                                                std::pair{VtkCompression::lz4, "vtkLZ4DataCompressor"}}) {
    writeTimeDirectory(caseDir_, "0.5", 0.5, ps, Dictionary(), {}, compression);
    EXPECT_NE(fileText(caseDir_ / "0.5" / "fluid.vtp").find(std::string("compressor=\"") + compressor + "\""),
              std::string::npos)
        << compressor;
    const auto back = readTimeDirectory(caseDir_ / "0.5");
    ASSERT_EQ(back.size(), ps.size());
    EXPECT_EQ(mismatches<Vec3>(ps, back, "position", order), 0u) << compressor;
    EXPECT_EQ(mismatches<Vec3>(ps, back, "U", order), 0u) << compressor;
    EXPECT_EQ(mismatches<scalar>(ps, back, "p", order), 0u) << compressor;
    EXPECT_EQ(mismatches<globalId>(ps, back, "origin", order), 0u) << compressor;
  }
}

TEST_F(TimeDirectoryTest, ExistingDirectoryIsReplaced) {
  auto ps = makeParticles(60);
  writeTimeDirectory(caseDir_, "0.5", 0.5, ps, Dictionary());
  for (auto& t : ps.types()) t = 0;
  ps.field<scalar>("p")[0] = 99.0;
  // What a write that crashed before its rename leaves behind.
  fs::create_directories(caseDir_ / ".0.5.tmp");
  std::ofstream(caseDir_ / ".0.5.tmp" / "junk.vtp") << "half a file";
  EXPECT_EQ(writeTimeDirectory(caseDir_, "0.5", 0.5, ps, Dictionary()), std::vector<std::string>{"fluid"});
  // The wall set of the first write must not survive in the new directory.
  EXPECT_FALSE(fs::exists(caseDir_ / "0.5" / "wall.vtp"));
  EXPECT_FALSE(fs::exists(caseDir_ / "0.5" / "junk.vtp"));
  const auto back = readTimeDirectory(caseDir_ / "0.5");
  ASSERT_EQ(back.size(), 60u);
  EXPECT_EQ(back.field<scalar>("p")[0], 99.0);
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(caseDir_)) names.push_back(entry.path().filename().string());
  EXPECT_EQ(names, std::vector<std::string>{"0.5"});
}

TEST_F(TimeDirectoryTest, ListSkipsIncompleteAndNonNumericDirectories) {
  const auto ps = makeParticles(10);
  for (const auto* name : {"0.1", "1e-3", "2", "0.30000000000000004"})
    writeTimeDirectory(caseDir_, name, std::stod(name), ps, Dictionary());
  // A write interrupted before its rename, and directories that are not times.
  fs::create_directories(caseDir_ / ".0.4.tmp");
  std::ofstream(caseDir_ / ".0.4.tmp" / "state") << "sets ();\n";
  fs::create_directories(caseDir_ / "0.6");  // no state
  fs::create_directories(caseDir_ / "constant");
  std::ofstream(caseDir_ / "constant" / "state") << "\n";
  fs::create_directories(caseDir_ / "1x");
  std::ofstream(caseDir_ / "1x" / "state") << "\n";
  std::ofstream(caseDir_ / "3") << "a file, not a directory\n";

  const auto times = listTimeDirectories(caseDir_);
  std::vector<std::string> names;
  std::vector<scalar> values;
  for (const auto& t : times) {
    names.push_back(t.name);
    values.push_back(t.time);
  }
  EXPECT_EQ(names, (std::vector<std::string>{"1e-3", "0.1", "0.30000000000000004", "2"}));
  EXPECT_EQ(values, (std::vector<scalar>{1e-3, 0.1, 0.30000000000000004, 2.0}));
  EXPECT_TRUE(listTimeDirectories(caseDir_ / "noSuchCase").empty());
}

TEST_F(TimeDirectoryTest, PvdIndexesEverySetAtEveryTime) {
  auto ps = makeParticles(30);
  auto fluidOnly = ps;
  for (auto& t : fluidOnly.types()) t = 0;
  auto wallOnly = ps;
  for (auto& t : wallOnly.types()) t = 2;
  writeTimeDirectory(caseDir_, "0", 0.0, wallOnly, Dictionary());
  writeTimeDirectory(caseDir_, "0.3", 0.30000000000000004, ps, Dictionary());
  writeTimeDirectory(caseDir_, "0.1", 0.1, fluidOnly, Dictionary());
  fs::create_directories(caseDir_ / ".0.4.tmp");
  std::ofstream(caseDir_ / ".0.4.tmp" / "state") << "sets (fluid);\n";
  writePvdIndex(caseDir_);

  const auto pvd = caseDir_ / "myCase.pvd";
  ASSERT_TRUE(fs::is_regular_file(pvd));
  EXPECT_FALSE(fs::exists(caseDir_ / ".myCase.pvd.tmp"));
  auto parser = vtkSmartPointer<vtkXMLDataParser>::New();
  const std::string xml = fileText(pvd);
  parser->SetFileName(pvd.c_str());
  ASSERT_EQ(parser->Parse(), 1) << xml;
  vtkXMLDataElement* root = parser->GetRootElement();
  ASSERT_NE(root, nullptr);
  EXPECT_STREQ(root->GetName(), "VTKFile");
  EXPECT_STREQ(root->GetAttribute("type"), "Collection");
  EXPECT_STREQ(root->GetAttribute("version"), "0.1");
  EXPECT_STREQ(root->GetAttribute("byte_order"), "LittleEndian");
  vtkXMLDataElement* collection = root->FindNestedElementWithName("Collection");
  ASSERT_NE(collection, nullptr);

  std::vector<std::string> rows;
  for (int i = 0; i < collection->GetNumberOfNestedElements(); ++i) {
    auto* e = collection->GetNestedElement(i);
    EXPECT_STREQ(e->GetName(), "DataSet");
    rows.push_back(std::string(e->GetAttribute("timestep")) + " " + e->GetAttribute("part") + " " +
                   e->GetAttribute("file"));
  }
  // vtkXMLDataElement drops empty attributes; ParaView wants group="" all the same.
  std::size_t groups = 0;
  for (auto at = xml.find(" group=\"\" "); at != std::string::npos; at = xml.find(" group=\"\" ", at + 1)) ++groups;
  EXPECT_EQ(groups, rows.size());
  // The wall appears first, so it is part 0 at every time.
  EXPECT_EQ(rows, (std::vector<std::string>{"0 0 0/wall.vtp", "0.1 1 0.1/fluid.vtp", "0.3 1 0.3/fluid.vtp",
                                            "0.3 0 0.3/wall.vtp"}));
  for (const auto& row : rows) EXPECT_TRUE(fs::is_regular_file(caseDir_ / row.substr(row.rfind(' ') + 1))) << row;

  // A trailing slash names the same case.
  writePvdIndex(caseDir_.string() + "/");
  EXPECT_EQ(fileText(pvd), xml);
}

TEST_F(TimeDirectoryTest, MissingVtpIsAnErrorNamingTheFile) {
  writeTimeDirectory(caseDir_, "0.1", 0.1, makeParticles(20), Dictionary());
  fs::remove(caseDir_ / "0.1" / "wall.vtp");
  const auto message = fatalMessage([&] { readTimeDirectory(caseDir_ / "0.1"); });
  EXPECT_NE(message.find("wall.vtp"), std::string::npos) << message;
}

TEST_F(TimeDirectoryTest, TruncatedVtpIsAnErrorNamingTheFile) {
  writeTimeDirectory(caseDir_, "0.1", 0.1, makeParticles(2000), Dictionary());
  const auto file = caseDir_ / "0.1" / "fluid.vtp";
  fs::resize_file(file, fs::file_size(file) / 2);
  const auto message = fatalMessage([&] { readTimeDirectory(caseDir_ / "0.1"); });
  EXPECT_NE(message.find("fluid.vtp"), std::string::npos) << message;
}

TEST_F(TimeDirectoryTest, GarbageVtpIsAnErrorNamingTheFile) {
  writeTimeDirectory(caseDir_, "0.1", 0.1, makeParticles(20), Dictionary());
  std::ofstream(caseDir_ / "0.1" / "wall.vtp") << "<VTKFile type=\"PolyData\"><PolyData><Piece NumberOfPoints=\"3\"";
  const auto message = fatalMessage([&] { readTimeDirectory(caseDir_ / "0.1"); });
  EXPECT_NE(message.find("wall.vtp"), std::string::npos) << message;
}

TEST_F(TimeDirectoryTest, UnwritableVtpIsAnErrorNamingTheFile) {
  const auto ps = makeParticles(10);
  const auto file = caseDir_ / "noSuchDirectory" / "fluid.vtp";
  const auto message = fatalMessage([&] { writeVtpFile(file, ps, {0, 1, 2}, {"id"}, 0.0); });
  EXPECT_NE(message.find(file.string()), std::string::npos) << message;
}

TEST_F(TimeDirectoryTest, ForeignArrayTypeIsAnErrorNamingFileAndArray) {
  // A Float32 array, as a tool other than Spume might write.
  auto polyData = vtkSmartPointer<vtkPolyData>::New();
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->InsertNextPoint(0, 0, 0);
  polyData->SetPoints(points);
  auto rho = vtkSmartPointer<vtkFloatArray>::New();
  rho->SetName("rho");
  rho->InsertNextValue(1.0f);
  polyData->GetPointData()->AddArray(rho);
  auto writer = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
  const auto file = caseDir_ / "foreign.vtp";
  writer->SetFileName(file.c_str());
  writer->SetInputData(polyData);
  ASSERT_EQ(writer->Write(), 1);
  const auto message = fatalMessage([&] { readVtpFile(file); });
  EXPECT_NE(message.find("foreign.vtp"), std::string::npos) << message;
  EXPECT_NE(message.find("'rho'"), std::string::npos) << message;
}

TEST_F(TimeDirectoryTest, StateWithoutDimensionsIsAnError) {
  writeTimeDirectory(caseDir_, "0.1", 0.1, makeParticles(20), Dictionary());
  std::ofstream(caseDir_ / "0.1" / "state") << "typeNames (fluid dummy wall);\nsets (fluid wall);\n";
  std::string file;
  try {
    readTimeDirectory(caseDir_ / "0.1");
  } catch (const FatalIOError& e) {
    file = e.file();
    EXPECT_NE(std::string(e.what()).find("dimensions"), std::string::npos) << e.what();
  }
  EXPECT_NE(file.find("state"), std::string::npos);
}

TEST_F(TimeDirectoryTest, SetOfWrongTypeIsAnError) {
  const auto ps = makeParticles(20);
  writeTimeDirectory(caseDir_, "0.1", 0.1, ps, Dictionary());
  // The state now claims the files hold the sets in the other order.
  std::ofstream(caseDir_ / "0.1" / "state") << "dimensions 2;\ntypeNames (wall dummy fluid);\nsets (fluid wall);\n";
  const auto message = fatalMessage([&] { readTimeDirectory(caseDir_ / "0.1"); });
  EXPECT_NE(message.find("fluid.vtp"), std::string::npos) << message;
}
