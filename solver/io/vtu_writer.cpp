#include "io/vtu_writer.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkFloatArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkStringArray.h>
#include <vtkTypeInt64Array.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace sedsph {

namespace {

vtkSmartPointer<vtkDataArray> realArray(bool float64, const char* name, int components, vtkIdType n) {
  vtkSmartPointer<vtkDataArray> a;
  if (float64)
    a = vtkSmartPointer<vtkDoubleArray>::New();
  else
    a = vtkSmartPointer<vtkFloatArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(n);
  return a;
}

template <class Get>
void addReal(vtkPointData* pd, bool float64, const char* name, const std::vector<std::size_t>& order, Get get) {
  auto a = realArray(float64, name, 1, static_cast<vtkIdType>(order.size()));
  for (std::size_t k = 0; k < order.size(); ++k) a->SetComponent(static_cast<vtkIdType>(k), 0, get(order[k]));
  pd->AddArray(a);
}

template <class Get>
void addInt(vtkPointData* pd, const char* name, const std::vector<std::size_t>& order, Get get) {
  vtkNew<vtkIntArray> a;
  a->SetName(name);
  a->SetNumberOfTuples(static_cast<vtkIdType>(order.size()));
  for (std::size_t k = 0; k < order.size(); ++k) a->SetValue(static_cast<vtkIdType>(k), get(order[k]));
  pd->AddArray(a);
}

void addFieldData(vtkUnstructuredGrid* grid, const FrameInfo& info) {
  vtkFieldData* fd = grid->GetFieldData();
  vtkNew<vtkDoubleArray> time;
  time->SetName("TimeValue");
  time->InsertNextValue(info.time);
  fd->AddArray(time);
  vtkNew<vtkStringArray> names;
  names->SetName("phase_names");
  vtkNew<vtkDoubleArray> rho0;
  rho0->SetName("phase_rho0");
  for (const auto& p : *info.phases) {
    names->InsertNextValue(p.name);
    rho0->InsertNextValue(p.rho0);
  }
  fd->AddArray(names);
  fd->AddArray(rho0);
  vtkNew<vtkStringArray> kinds;
  kinds->SetName("kind_names");
  for (auto k : kKindNames) kinds->InsertNextValue(std::string(k));
  fd->AddArray(kinds);
  if (std::find(info.fields.begin(), info.fields.end(), "rigid") != info.fields.end()) {
    // The meaning of each value of the `rigid` field, by index (written with the field it explains).
    vtkNew<vtkStringArray> rigidNames;
    rigidNames->SetName("rigid_names");
    for (auto k : rigid::kNames) rigidNames->InsertNextValue(std::string(k));
    fd->AddArray(rigidNames);
  }
  for (auto [name, v] : {std::pair{"dr", info.dr}, std::pair{"h", info.h}}) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    a->InsertNextValue(v);
    fd->AddArray(a);
  }
  vtkNew<vtkStringArray> c;
  c->SetName("case");
  c->InsertNextValue(info.caseName);
  fd->AddArray(c);
}

/// The VTK XML type name of an array ("Float32", "Int64", ...).
std::string xmlType(vtkDataArray* a) {
  const int type = a->GetDataType();
  const bool real = type == VTK_FLOAT || type == VTK_DOUBLE;
  return (real ? "Float" : "Int") + std::to_string(8 * a->GetDataTypeSize());
}

/// The .pvtu's declaration of a grid's points and point arrays.
std::string declaration(vtkUnstructuredGrid* grid) {
  std::string d = "    <PPointData>\n";
  vtkPointData* pd = grid->GetPointData();
  for (int k = 0; k < pd->GetNumberOfArrays(); ++k) {
    vtkDataArray* a = pd->GetArray(k);
    d += "      <PDataArray type=\"" + xmlType(a) + "\" Name=\"" + a->GetName() + "\" NumberOfComponents=\"" +
         std::to_string(a->GetNumberOfComponents()) + "\"/>\n";
  }
  d += "    </PPointData>\n    <PPoints>\n      <PDataArray type=\"" + xmlType(grid->GetPoints()->GetData()) +
       "\" Name=\"Points\" NumberOfComponents=\"3\"/>\n    </PPoints>\n";
  return d;
}

/// Writes the particles `order` (any order: written by id) and returns the .pvtu declaration of the file.
std::string writeParticles(const std::string& path, const ParticleSet& ps, const FrameInfo& info,
                           std::vector<std::size_t> order) {
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return ps.id[a] < ps.id[b]; });
  const auto n = static_cast<vtkIdType>(order.size());

  vtkNew<vtkUnstructuredGrid> grid;
  vtkNew<vtkPoints> points;
  points->SetDataType(info.float64 ? VTK_DOUBLE : VTK_FLOAT);
  points->SetNumberOfPoints(n);
  for (vtkIdType k = 0; k < n; ++k) points->SetPoint(k, ps.x[order[k]], 0.0, ps.z[order[k]]);
  grid->SetPoints(points);
  vtkNew<vtkCellArray> cells;
  for (vtkIdType k = 0; k < n; ++k) cells->InsertNextCell(1, &k);
  grid->SetCells(VTK_VERTEX, cells);

  vtkPointData* pd = grid->GetPointData();
  const auto has = [&](const char* f) { return std::find(info.fields.begin(), info.fields.end(), f) != info.fields.end(); };
  if (has("velocity")) {
    auto v = realArray(info.float64, "velocity", 3, n);
    for (vtkIdType k = 0; k < n; ++k) {
      const double t[3] = {ps.vx[order[k]], 0.0, ps.vz[order[k]]};
      v->SetTuple(k, t);
    }
    pd->AddArray(v);
  }
  if (has("pressure")) addReal(pd, info.float64, "pressure", order, [&](std::size_t i) { return ps.p[i]; });
  if (has("density")) addReal(pd, info.float64, "density", order, [&](std::size_t i) { return ps.rho[i]; });
  if (has("mass")) addReal(pd, info.float64, "mass", order, [&](std::size_t i) { return ps.m[i]; });
  if (has("mu_eff")) addReal(pd, info.float64, "mu_eff", order, [&](std::size_t i) { return ps.mu[i]; });
  if (has("phase"))
    addInt(pd, "phase", order, [&](std::size_t i) { return ps.phase[i] == kNoPhase ? -1 : int{ps.phase[i]}; });
  if (has("id")) {
    vtkNew<vtkTypeInt64Array> a;
    a->SetName("id");
    a->SetNumberOfTuples(n);
    for (vtkIdType k = 0; k < n; ++k) a->SetValue(k, ps.id[order[k]]);
    pd->AddArray(a);
  }
  if (has("kind")) addInt(pd, "kind", order, [&](std::size_t i) { return static_cast<int>(ps.kind[i]); });
  if (has("rigid")) addInt(pd, "rigid", order, [&](std::size_t i) { return int{ps.rigid[i]}; });
  for (const auto& f : ps.extra.fields()) {
    if (!has(f.name.c_str())) continue;
    if (f.type == FieldType::Flag)
      addInt(pd, f.name.c_str(), order, [&](std::size_t i) { return static_cast<int>(f.values[i]); });
    else
      addReal(pd, info.float64, f.name.c_str(), order, [&](std::size_t i) { return f.values[i]; });
  }
  addFieldData(grid, info);

  // The VTK writer's return value does not tell a full disk from success (it returns 1 after a short
  // write), so it writes into memory and the bytes go to disk through writeFileAtomically.
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->WriteToOutputStringOn();
  writer->SetInputData(grid);
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  writer->SetCompressorTypeToZLib();
  writer->SetCompressionLevel(info.compressionLevel);
  if (writer->Write() != 1) throw IoError("cannot write " + path + ": the VTK writer failed");
  writeFileAtomically(path, writer->GetOutputString());
  return declaration(grid);
}

}  // namespace

void writeVtu(const std::string& path, const ParticleSet& ps, const FrameInfo& info,
              const std::vector<std::size_t>& subset) {
  std::vector<std::size_t> order = subset;
  if (order.empty()) {
    order.resize(ps.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
  }
  writeParticles(path, ps, info, std::move(order));
}

std::string writeVtuPiece(const std::string& path, const ParticleSet& ps, const FrameInfo& info,
                          const std::vector<std::size_t>& subset) {
  return writeParticles(path, ps, info, subset);
}

void writePvtu(const std::string& path, const std::string& declaration, const std::vector<std::string>& pieces) {
  std::string text = "<?xml version=\"1.0\"?>\n<VTKFile type=\"PUnstructuredGrid\" version=\"1.0\" "
                     "byte_order=\"LittleEndian\" header_type=\"UInt64\">\n  <PUnstructuredGrid GhostLevel=\"0\">\n";
  text += declaration;
  for (const auto& p : pieces) text += "    <Piece Source=\"" + p + "\"/>\n";
  text += "  </PUnstructuredGrid>\n</VTKFile>\n";
  writeFileAtomically(path, text);
}

}  // namespace sedsph
