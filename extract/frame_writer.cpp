// writeFrame: a Frame as a contract VTU (docs/output-format.md) -- for test fixtures and extract-bench,
// so that they exercise the same reader path as a solver run.
#include <vtkCellArray.h>
#include <vtkCellType.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include "extract_error.hpp"
#include "frame.hpp"

namespace sedsph::extract {
namespace {

vtkSmartPointer<vtkDoubleArray> scalar(const char* name, double value) {
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->InsertNextValue(value);
  return a;
}

vtkSmartPointer<vtkIntArray> intArray(const char* name, const std::vector<int>& values) {
  auto a = vtkSmartPointer<vtkIntArray>::New();
  a->SetName(name);
  a->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
  for (std::size_t i = 0; i < values.size(); ++i) a->SetValue(static_cast<vtkIdType>(i), values[i]);
  return a;
}

}  // namespace

void writeFrame(const Frame& f, const std::filesystem::path& file) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToFloat();   // the contract's default precision
  points->SetNumberOfPoints(static_cast<vtkIdType>(f.size()));
  auto grid = vtkSmartPointer<vtkUnstructuredGrid>::New();
  grid->Allocate(static_cast<vtkIdType>(f.size()));
  for (std::size_t i = 0; i < f.size(); ++i) {
    const auto id = static_cast<vtkIdType>(i);
    points->SetPoint(id, f.x[i], 0.0, f.z[i]);
    grid->InsertNextCell(VTK_VERTEX, 1, &id);
  }
  grid->SetPoints(points);
  grid->GetPointData()->AddArray(intArray("phase", f.phase));
  grid->GetPointData()->AddArray(intArray("kind", f.kind));
  auto names = vtkSmartPointer<vtkStringArray>::New();
  names->SetName("phase_names");
  for (const auto& n : f.phaseNames) names->InsertNextValue(n);
  auto kinds = vtkSmartPointer<vtkStringArray>::New();
  kinds->SetName("kind_names");
  for (const char* n : {"fluid", "wall", "dummy", "buffer"}) kinds->InsertNextValue(n);
  grid->GetFieldData()->AddArray(scalar("TimeValue", f.time));
  grid->GetFieldData()->AddArray(scalar("dr", f.dr));
  grid->GetFieldData()->AddArray(names);
  grid->GetFieldData()->AddArray(kinds);
  auto writer = vtkSmartPointer<vtkXMLUnstructuredGridWriter>::New();
  writer->SetFileName(file.c_str());
  writer->SetInputData(grid);
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  writer->SetCompressorTypeToZLib();
  if (writer->Write() != 1) throw ExtractError(file.string() + ": cannot write VTU file");
}

}  // namespace sedsph::extract
