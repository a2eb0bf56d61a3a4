#include "io/VtpFile.hpp"

#include <vtkCallbackCommand.h>
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkExecutive.h>
#include <vtkFieldData.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTypeInt32Array.h>
#include <vtkTypeInt64Array.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPolyDataWriter.h>

#include <cerrno>
#include <cstring>
#include <numeric>
#include <sstream>

namespace Spume {

namespace {

namespace fs = std::filesystem;

// Gathers what VTK reports through ErrorEvent/WarningEvent. Without an
// observer VTK only prints to its output window and carries on, so a
// truncated or corrupt file would come back as a silently short data set.
class VtkErrorCollector {
 public:
  VtkErrorCollector() : command_(vtkSmartPointer<vtkCallbackCommand>::New()) {
    command_->SetClientData(&messages_);
    command_->SetCallback(&VtkErrorCollector::collect);
  }
  void watch(vtkObject* object) {
    if (!object) return;
    object->AddObserver(vtkCommand::ErrorEvent, command_);
    object->AddObserver(vtkCommand::WarningEvent, command_);
  }
  vtkCommand* command() const { return command_; }
  bool failed() const { return !messages_.empty(); }
  // Nothing said but the executive's failed request.
  bool onlyPipelineFailure() const {
    for (const auto& m : messages_)
      if (m.rfind("Algorithm ", 0) != 0) return false;
    return true;
  }
  // The causes; the executive's "Algorithm ... returned failure for request"
  // (a dump of the pipeline request) only when there is nothing else.
  std::string messages() const {
    std::string text;
    for (const auto& m : messages_)
      if (m.rfind("Algorithm ", 0) != 0) text += (text.empty() ? "" : "; ") + m;
    return text.empty() ? "the VTK pipeline failed" : text;
  }

 private:
  // VTK's message is "ERROR: In <source file>, line N\n<class> (<address>): text\n...";
  // the first line of the text is what means something to a user.
  static void collect(vtkObject*, unsigned long, void* clientData, void* callData) {
    auto& messages = *static_cast<std::vector<std::string>*>(clientData);
    std::istringstream lines(callData ? static_cast<const char*>(callData) : "");
    std::string line;
    while (std::getline(lines, line)) {
      if (line.empty() || line.rfind("ERROR: In ", 0) == 0 || line.rfind("Warning: In ", 0) == 0) continue;
      const auto colon = line.find("): ");
      messages.push_back(colon == std::string::npos ? line : line.substr(colon + 3));
      return;
    }
    messages.push_back("unknown VTK error");
  }

  vtkSmartPointer<vtkCallbackCommand> command_;
  std::vector<std::string> messages_;
};

// The VTK array and component count a field type is stored in.
template <class T>
struct VtkArrayOf;
template <>
struct VtkArrayOf<scalar> {
  using type = vtkDoubleArray;
  static constexpr int components = 1;
};
template <>
struct VtkArrayOf<Vec3> {
  using type = vtkDoubleArray;
  static constexpr int components = 3;
};
template <>
struct VtkArrayOf<label> {
  using type = vtkTypeInt32Array;
  static constexpr int components = 1;
};
template <>
struct VtkArrayOf<globalId> {
  using type = vtkTypeInt64Array;
  static constexpr int components = 1;
};

static_assert(sizeof(Vec3) == 3 * sizeof(scalar), "Vec3 must be three packed doubles");
static_assert(sizeof(vtkTypeInt64) == sizeof(globalId) && sizeof(vtkTypeInt32) == sizeof(label));

const scalar* componentData(const Vec3* v) { return v->data(); }
template <class T>
const T* componentData(const T* v) {
  return v;
}

// Memory for the gathered arrays and the cell numbering, kept from one
// write to the next on the same thread. A run writes the same sizes again and
// again, and fresh memory costs a page fault per 4 KiB on first touch; on the
// virtual machines measured that made gathering a 1 M-particle set cost five
// times the write itself (benchVtkWrite, wallPercent:10).
class ScratchMemory {
 public:
  // The next buffer of this write, with room for at least `bytes`.
  void* next(std::size_t bytes) {
    if (buffers_.size() <= next_) buffers_.resize(next_ + 1);
    auto& buffer = buffers_[next_++];
    if (buffer.size() < bytes) {
      buffer = std::vector<std::byte>();
      buffer.resize(bytes);
    }
    return buffer.data();
  }
  void restart() { next_ = 0; }
  // 0, 1, 2, ..., n: the offsets of n vertex cells, and (without the last)
  // their connectivity.
  vtkIdType* numbering(std::size_t n) {
    if (numbers_.size() < n + 1) {
      numbers_.resize(n + 1);
      std::iota(numbers_.begin(), numbers_.end(), vtkIdType{0});
    }
    return numbers_.data();
  }

 private:
  std::vector<std::vector<std::byte>> buffers_;
  std::vector<vtkIdType> numbers_;
  std::size_t next_ = 0;
};

// A VTK array holding values[rows]: a view of the field's memory when the
// rows are one contiguous block (one particle type, or particles sorted by
// type), else the values gathered into scratch memory. VTK only reads
// either, and the array dies before the memory changes.
template <class T>
vtkSmartPointer<vtkDataArray> makeArray(const std::string& name, const std::vector<T>& values,
                                        const std::vector<std::size_t>& rows, bool contiguous, ScratchMemory& scratch) {
  using Array = typename VtkArrayOf<T>::type;
  using Value = typename Array::ValueType;
  constexpr int nc = VtkArrayOf<T>::components;
  const std::size_t n = rows.size();
  auto array = vtkSmartPointer<Array>::New();
  array->SetName(name.c_str());
  array->SetNumberOfComponents(nc);
  if (n == 0) return array;
  Value* data;
  if (contiguous) {
    data = static_cast<Value*>(const_cast<void*>(static_cast<const void*>(componentData(&values[rows.front()]))));
  } else {
    data = static_cast<Value*>(scratch.next(n * nc * sizeof(Value)));
    for (std::size_t k = 0; k < n; ++k) {
      const auto* in = componentData(&values[rows[k]]);
      for (int c = 0; c < nc; ++c) data[nc * k + c] = static_cast<Value>(in[c]);
    }
  }
  array->SetArray(data, static_cast<vtkIdType>(n * nc), 1);
  return array;
}

// One VTK_VERTEX cell per point, from offset and connectivity arrays (not
// InsertNextCell per point, which costs several times as much at 1 M).
vtkSmartPointer<vtkCellArray> vertexCells(std::size_t n, ScratchMemory& scratch) {
  vtkIdType* numbers = scratch.numbering(n);
  auto offsets = vtkSmartPointer<vtkTypeInt64Array>::New();
  offsets->SetArray(numbers, static_cast<vtkIdType>(n + 1), 1);
  auto connectivity = vtkSmartPointer<vtkTypeInt64Array>::New();
  connectivity->SetArray(numbers, static_cast<vtkIdType>(n), 1);
  auto cells = vtkSmartPointer<vtkCellArray>::New();
  cells->SetData(offsets, connectivity);
  return cells;
}

bool isInt64(int vtkType) {
  return vtkType == VTK_LONG_LONG || vtkType == VTK_ID_TYPE || (vtkType == VTK_LONG && sizeof(long) == 8);
}
bool isInt32(int vtkType) { return vtkType == VTK_INT || (vtkType == VTK_LONG && sizeof(long) == 4); }

// Constructed from the range in one pass: a sized vector first would zero
// every page before the copy touches it again.
template <class T, class Source>
std::vector<T> copyValues(vtkDataArray* array, std::size_t n) {
  const auto* in = static_cast<const Source*>(array->GetVoidPointer(0));
  return std::vector<T>(in, in + n);
}

// Vec3 leaves its storage uninitialised, so the memcpy is the only pass.
std::vector<Vec3> copyVectors(vtkDataArray* array, std::size_t n) {
  std::vector<Vec3> values(n);
  if (n > 0) std::memcpy(values.data()->data(), array->GetVoidPointer(0), n * sizeof(Vec3));
  return values;
}

}  // namespace

void writeVtpFile(const fs::path& file, const ParticleSet& particles, const std::vector<std::size_t>& rows,
                  const std::vector<std::string>& fields, scalar time, VtkCompression compression) {
  const std::size_t n = rows.size();
  bool contiguous = true;
  for (std::size_t k = 0; k < n && contiguous; ++k) contiguous = rows[k] == rows.front() + k;

  thread_local ScratchMemory scratch;
  scratch.restart();
  auto polyData = vtkSmartPointer<vtkPolyData>::New();
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(makeArray("Points", particles.positions(), rows, contiguous, scratch));
  polyData->SetPoints(points);
  polyData->SetVerts(vertexCells(n, scratch));
  for (const auto& name : fields) {
    if (name == "position") continue;
    if (!particles.hasField(name)) throw FatalError("writing '" + file.string() + "': no field '" + name + "'");
    std::visit(
        [&](const auto& values) {
          polyData->GetPointData()->AddArray(makeArray(name, values, rows, contiguous, scratch));
        },
        particles.fields().at(name));
  }
  auto timeValue = vtkSmartPointer<vtkDoubleArray>::New();
  timeValue->SetName("TimeValue");
  timeValue->SetNumberOfTuples(1);
  timeValue->SetValue(0, time);
  polyData->GetFieldData()->AddArray(timeValue);

  auto writer = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
  VtkErrorCollector errors;
  errors.watch(writer);
  errors.watch(writer->GetExecutive());
  writer->SetFileName(file.c_str());
  writer->SetInputData(polyData);
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  writer->SetHeaderTypeToUInt64();
  writer->SetIdTypeToInt64();
  switch (compression) {
    case VtkCompression::none:
      writer->SetCompressorTypeToNone();
      break;
    case VtkCompression::zlib:
      writer->SetCompressorTypeToZLib();
      break;
    case VtkCompression::lz4:
      writer->SetCompressorTypeToLZ4();
      break;
  }
  if (writer->Write() == 0 || errors.failed()) {
    // A full disk is the writer's error code, not a message of the pipeline.
    const unsigned long code = writer->GetErrorCode();
    std::string cause = errors.messages();
    if (code == vtkErrorCode::OutOfDiskSpaceError)
      cause = std::strerror(ENOSPC);
    else if (code != vtkErrorCode::NoError && code != vtkErrorCode::UnknownError && errors.onlyPipelineFailure())
      cause = vtkErrorCode::GetStringFromErrorCode(code);
    throw FatalError("cannot write " + quoted(file) + ": " + cause);
  }
}

VtpData readVtpFile(const fs::path& file) {
  const std::string where = quoted(file);
  std::error_code ec;
  if (!fs::is_regular_file(file, ec)) throw FatalError("cannot read " + where + ": no such file");

  auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
  VtkErrorCollector errors;
  errors.watch(reader);
  errors.watch(reader->GetExecutive());
  reader->SetReaderErrorObserver(errors.command());
  reader->SetParserErrorObserver(errors.command());
  reader->SetFileName(file.c_str());
  reader->Update();
  if (errors.failed()) throw FatalError("cannot read " + where + ": " + errors.messages());

  vtkPolyData* polyData = reader->GetOutput();
  const auto n = static_cast<std::size_t>(polyData->GetNumberOfPoints());
  VtpData data;
  if (n > 0) {
    vtkDataArray* points = polyData->GetPoints()->GetData();
    if (points->GetDataType() != VTK_DOUBLE || points->GetNumberOfComponents() != 3)
      throw FatalError("cannot read " + where + ": points are " + points->GetDataTypeAsString() +
                       ", Spume needs Float64 positions");
    data.points = copyVectors(points, n);
  }

  vtkPointData* pointData = polyData->GetPointData();
  for (int i = 0; i < pointData->GetNumberOfArrays(); ++i) {
    vtkAbstractArray* abstract = pointData->GetAbstractArray(i);
    const std::string name = abstract->GetName() ? abstract->GetName() : "";
    if (name.empty()) throw FatalError("cannot read " + where + ": point array " + std::to_string(i) + " has no name");
    if (static_cast<std::size_t>(abstract->GetNumberOfTuples()) != n)
      throw FatalError("cannot read " + where + ": array '" + name + "' has " +
                       std::to_string(abstract->GetNumberOfTuples()) + " values for " + std::to_string(n) + " points");
    auto* array = vtkDataArray::SafeDownCast(abstract);
    const int type = abstract->GetDataType();
    const int nc = abstract->GetNumberOfComponents();
    if (array && type == VTK_DOUBLE && nc == 1)
      data.arrays[name] = copyValues<scalar, double>(array, n);
    else if (array && type == VTK_DOUBLE && nc == 3)
      data.arrays[name] = copyVectors(array, n);
    else if (array && isInt32(type) && nc == 1)
      data.arrays[name] = copyValues<label, vtkTypeInt32>(array, n);
    else if (array && isInt64(type) && nc == 1)
      data.arrays[name] = copyValues<globalId, vtkTypeInt64>(array, n);
    else
      throw FatalError("cannot read " + where + ": array '" + name + "' is " + abstract->GetDataTypeAsString() +
                       " with " + std::to_string(nc) +
                       " components; Spume reads Float64 (1 or 3 components), Int32 and Int64 arrays");
  }
  return data;
}

}  // namespace Spume
