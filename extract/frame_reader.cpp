// readFrame: a contract frame (docs/output-format.md) into a Frame, with errors that name the file: a VTU
// file, or a .pvtu and its pieces (the parallel form), whose points are the pieces' in the order it lists them.
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkFieldData.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLDataReader.h>
#include <vtkXMLPUnstructuredGridReader.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <cmath>

#include "extract_error.hpp"
#include "frame.hpp"
#include "text.hpp"

namespace sedsph::extract {
namespace {

/// Collects the error messages of a reader (and of a .pvtu reader's piece readers) instead of letting VTK
/// print them and carry on; `culprit` is the file whose reader reported first.
class ErrorCollector : public vtkCommand {
 public:
  static ErrorCollector* New() { return new ErrorCollector; }
  void Execute(vtkObject* caller, unsigned long, void* callData) override {
    auto* reader = vtkXMLReader::SafeDownCast(caller);
    fail(reader != nullptr && reader->GetFileName() != nullptr ? reader->GetFileName() : "",
         callData != nullptr ? static_cast<const char*>(callData) : "");
  }
  void fail(const std::string& file, const std::string& text) {
    if (!failed) culprit = file;
    failed = true;
    message += text;
  }
  bool failed = false;
  std::string culprit, message;
};

/// The type of an array as a message shows it, e.g. "float[3]".
std::string typeName(vtkAbstractArray* a) {
  return std::string(a->GetDataTypeAsString()) + "[" + std::to_string(a->GetNumberOfComponents()) + "]";
}

/// How a piece's points and point arrays differ from those its .pvtu declares; "" when they agree.
std::string typeMismatch(vtkPointSet* piece, vtkPointSet* declared) {
  if (piece == nullptr || declared == nullptr) return "not read";
  const auto differ = [](vtkAbstractArray* a, vtkAbstractArray* b) {
    return a->GetDataType() != b->GetDataType() || a->GetNumberOfComponents() != b->GetNumberOfComponents();
  };
  if (piece->GetPoints() != nullptr && declared->GetPoints() != nullptr &&
      differ(piece->GetPoints()->GetData(), declared->GetPoints()->GetData()))
    return "its points are " + typeName(piece->GetPoints()->GetData()) + ", the .pvtu declares " +
           typeName(declared->GetPoints()->GetData());
  for (int k = 0; k < declared->GetPointData()->GetNumberOfArrays(); ++k) {
    vtkAbstractArray* d = declared->GetPointData()->GetAbstractArray(k);
    vtkAbstractArray* p = piece->GetPointData()->GetAbstractArray(d->GetName());
    if (p == nullptr) return std::string("it has no point array '") + d->GetName() + "', which the .pvtu declares";
    if (differ(p, d))
      return std::string("its point array '") + d->GetName() + "' is " + typeName(p) + ", the .pvtu declares " +
             typeName(d);
  }
  return "";
}

/// VTK's .pvtu reader made to name the piece at fault in `errors`. VTK's own reports a piece it cannot open
/// by its index only, keeps the errors of a piece it cannot read to the piece's reader (its output is then
/// empty, with no error), and copies each piece's arrays as raw bytes of the types the .pvtu declares
/// (a float64 piece behind a Float32 PPoints overruns the output): a piece whose types differ is refused.
class PvtuReader : public vtkXMLPUnstructuredGridReader {
 public:
  static PvtuReader* New();
  vtkTypeMacro(PvtuReader, vtkXMLPUnstructuredGridReader)   // no ";": the macro ends with a definition
  vtkSmartPointer<ErrorCollector> errors;

 protected:
  vtkXMLDataReader* CreatePieceReader() override {
    vtkXMLDataReader* piece = Superclass::CreatePieceReader();
    piece->AddObserver(vtkCommand::ErrorEvent, errors);
    return piece;
  }
  int CanReadPiece(int index) override {
    const std::string file = pieceFile(index);   // VTK drops the reader of a piece it cannot open
    const int ok = Superclass::CanReadPiece(index);
    if (ok == 0) errors->fail(file, "");
    return ok;
  }
  int ReadPieceData() override {
    if (errors->failed) return 0;   // read no piece after an error
    PieceReaders[Piece]->UpdatePiece(0, 1, UpdateGhostLevel);   // Superclass reads it again for free
    if (errors->failed) return 0;
    const std::string mismatch = typeMismatch(GetPieceInputAsPointSet(Piece), GetOutputAsPointSet());
    if (!mismatch.empty()) {
      errors->fail(pieceFile(Piece), mismatch);
      return 0;
    }
    if (Superclass::ReadPieceData() != 0) return 1;
    errors->fail(pieceFile(Piece), "");
    return 0;
  }

 private:
  std::string pieceFile(int index) {
    vtkXMLDataReader* piece = PieceReaders[index];
    return piece != nullptr && piece->GetFileName() != nullptr ? piece->GetFileName() : "";
  }
};
vtkStandardNewMacro(PvtuReader);

/// The grid of a VTU file, or of a .pvtu's pieces; throws naming the file and the piece at fault.
vtkSmartPointer<vtkUnstructuredGrid> readGrid(const std::filesystem::path& file) {
  auto errors = vtkSmartPointer<ErrorCollector>::New();
  const bool parallel = file.extension() == ".pvtu";
  vtkSmartPointer<PvtuReader> pvtu;
  vtkSmartPointer<vtkXMLReader> reader;
  if (parallel) {
    reader = pvtu = vtkSmartPointer<PvtuReader>::New();
    pvtu->errors = errors;
  } else {
    reader = vtkSmartPointer<vtkXMLUnstructuredGridReader>::New();
  }
  reader->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->SetFileName(file.c_str());
  reader->Update();
  const std::string details = errors->message.empty() ? "" : " (" + errors->message + ")";
  if (errors->failed && !errors->culprit.empty() && errors->culprit != file.string()) {
    const std::filesystem::path piece = errors->culprit;
    throw ExtractError(file.string() + ": piece " + piece.string() +
                       (std::filesystem::is_regular_file(piece) ? ": not a readable VTU piece" + details
                                                                : ": no such file"));
  }
  if (parallel && pvtu->GetNumberOfPieces() == 0) throw ExtractError(file.string() + ": lists no pieces");
  vtkSmartPointer<vtkUnstructuredGrid> grid = vtkUnstructuredGrid::SafeDownCast(reader->GetOutputDataObject(0));
  if (errors->failed || grid == nullptr || grid->GetPoints() == nullptr)
    throw ExtractError(file.string() + (parallel ? ": not a readable .pvtu file" : ": not a readable VTU file") +
                       details);
  return grid;
}

double fieldScalar(vtkFieldData* fd, const char* name, const std::filesystem::path& file) {
  vtkDataArray* a = fd != nullptr ? fd->GetArray(name) : nullptr;
  if (a == nullptr || a->GetNumberOfTuples() < 1)
    throw ExtractError(file.string() + ": field data '" + name + "' missing (docs/output-format.md)");
  const double v = a->GetTuple1(0);
  if (!std::isfinite(v)) throw ExtractError(file.string() + ": field data '" + name + "' is not finite");
  return v;
}

std::vector<int> intPointArray(vtkPointData* pd, const char* name, std::size_t n) {
  std::vector<int> values;
  vtkDataArray* a = pd->GetArray(name);
  if (a == nullptr) return values;
  values.resize(n);
  for (std::size_t i = 0; i < n; ++i) values[i] = static_cast<int>(a->GetTuple1(static_cast<vtkIdType>(i)));
  return values;
}

}  // namespace

int Frame::phaseIndex(const std::string& name) const {
  for (std::size_t k = 0; k < phaseNames.size(); ++k)
    if (phaseNames[k] == name) return static_cast<int>(k);
  throw ExtractError("phase '" + name + "' not in " + file.string() + "; phases: " + joinNames(phaseNames));
}

Frame readFrame(const std::filesystem::path& file) {
  if (!std::filesystem::is_regular_file(file)) throw ExtractError(file.string() + ": no such frame file");
  const vtkSmartPointer<vtkUnstructuredGrid> grid = readGrid(file);

  Frame f;
  f.file = file;
  vtkFieldData* fd = grid->GetFieldData();
  f.time = fieldScalar(fd, "TimeValue", file);
  f.dr = fieldScalar(fd, "dr", file);
  if (!(f.dr > 0.0))
    throw ExtractError(file.string() + ": field data 'dr' must be a positive spacing in m; got " + formatNumber(f.dr));
  auto* names = vtkStringArray::SafeDownCast(fd->GetAbstractArray("phase_names"));
  if (names == nullptr) throw ExtractError(file.string() + ": field data 'phase_names' missing");
  for (vtkIdType k = 0; k < names->GetNumberOfValues(); ++k) f.phaseNames.push_back(names->GetValue(k));

  const auto n = static_cast<std::size_t>(grid->GetNumberOfPoints());
  vtkDataArray* pts = grid->GetPoints()->GetData();
  f.x.resize(n);
  f.z.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    f.x[i] = pts->GetComponent(static_cast<vtkIdType>(i), 0);
    f.z[i] = pts->GetComponent(static_cast<vtkIdType>(i), 2);
    if (!std::isfinite(f.x[i]) || !std::isfinite(f.z[i]))
      throw ExtractError(file.string() + ": point " + std::to_string(i) + " has a non-finite position (" +
                         formatNumber(f.x[i]) + ", " + formatNumber(f.z[i]) + "); a solver frame never has one");
  }
  f.phase = intPointArray(grid->GetPointData(), "phase", n);
  if (f.phase.size() != n) throw ExtractError(file.string() + ": point array 'phase' missing");
  for (const int p : f.phase)
    if (p < kNoPhase || p >= static_cast<int>(f.phaseNames.size()))
      throw ExtractError(file.string() + ": point array 'phase' holds " + std::to_string(p) + " but field data " +
                         "'phase_names' has " + std::to_string(f.phaseNames.size()) + " phases");
  f.kind = intPointArray(grid->GetPointData(), "kind", n);
  if (f.kind.size() != n) {  // no kind array: particles with a phase are fluid, the others walls
    f.kind.resize(n);
    for (std::size_t i = 0; i < n; ++i)
      f.kind[i] = static_cast<int>(f.phase[i] >= 0 ? ParticleKind::Fluid : ParticleKind::Wall);
  }
  return f;
}

}  // namespace sedsph::extract
