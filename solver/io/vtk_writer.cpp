#include "io/vtk_writer.hpp"
#include "engine/capillary_state.hpp"
#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkErrorCode.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

namespace pendular::io {

namespace {
// Whether the file ends with the closing tag of a VTK XML file: the writer's last act, so
// a file cut short by a full disk does not have it.
bool ends_complete(const std::string& path) {
  std::ifstream f(path, std::ios::binary | std::ios::ate);
  if (!f) return false;
  const std::streamoff size = f.tellg();
  const std::streamoff n = std::min<std::streamoff>(size, 64);
  std::string tail(static_cast<std::size_t>(n), '\0');
  f.seekg(size - n);
  f.read(tail.data(), n);
  return f && tail.find("</VTKFile>") != std::string::npos;
}

// PATH.part, checked (the writer's error code and the file's end: VTK 9.1's Write()
// returns 1 even when the disk is full), then renamed; on failure .part is removed.
void commit_part(const std::string& part, const std::string& path, const std::string& failure) {
  if (!failure.empty() || !ends_complete(part)) {
    std::error_code ec;
    std::filesystem::remove(part, ec);
    throw std::runtime_error("cannot write '" + path +
                             "': " + (failure.empty() ? "the file is incomplete" : failure));
  }
  std::filesystem::rename(part, path);
}

void write_polydata(vtkPolyData* data, const std::string& path) {
  vtkNew<vtkXMLPolyDataWriter> w;
  const std::string part = path + ".part";
  w->SetFileName(part.c_str());
  w->SetInputData(data);
  w->SetDataModeToAppended();
  w->EncodeAppendedDataOff();
  w->SetCompressorTypeToZLib();
  // VTK's own multi-line report is replaced by the one-line error below.
  const bool display = vtkObject::GetGlobalWarningDisplay();
  vtkObject::GlobalWarningDisplayOff();
  const int ok = w->Write();
  vtkObject::SetGlobalWarningDisplay(display);
  const unsigned long code = w->GetErrorCode();
  std::string failure;
  // Codes below UserError are the system's errno (ENOSPC on a full disk); vtkErrorCode's
  // names for its own codes live in a VTK module this code does not link.
  if (code != vtkErrorCode::NoError && code < vtkErrorCode::UserError)
    failure = std::strerror(static_cast<int>(code));
  else if (code == vtkErrorCode::OutOfDiskSpaceError)
    failure = "out of disk space";
  else if (code != vtkErrorCode::NoError)
    failure = "VTK error code " + std::to_string(code);
  else if (ok != 1)
    failure = "VTK's writer failed";
  commit_part(part, path, failure);
}

vtkNew<vtkDoubleArray> vector_array(const char* name, const SphereVectors& v) {
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(3);
  a->SetNumberOfTuples(static_cast<vtkIdType>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i)
    a->SetTuple3(static_cast<vtkIdType>(i), v[i][0], v[i][1], v[i][2]);
  return a;
}
} // namespace

VtkSeriesWriter::VtkSeriesWriter(std::string out_dir) : out_dir_(std::move(out_dir)) {
  std::filesystem::create_directories(out_dir_ + "/vtk");
}

void VtkSeriesWriter::write(const Simulation& sim, const std::string& name) {
  const Particles& P = sim.particles;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(P.size()));
  for (std::size_t i = 0; i < P.size(); ++i)
    points->SetPoint(static_cast<vtkIdType>(i), P.position[i][0], P.position[i][1],
                     P.position[i][2]);
  vtkNew<vtkCellArray> verts;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const vtkIdType id = static_cast<vtkIdType>(i);
    verts->InsertNextCell(1, &id);
  }
  vtkNew<vtkPolyData> particles;
  particles->SetPoints(points);
  particles->SetVerts(verts);
  vtkNew<vtkDoubleArray> radius;
  radius->SetName("radius");
  for (double r : P.radius) radius->InsertNextValue(r);
  vtkNew<vtkIntArray> ids;
  ids->SetName("id");
  for (std::size_t i = 0; i < P.size(); ++i) ids->InsertNextValue(static_cast<int>(i));
  particles->GetPointData()->AddArray(radius);
  particles->GetPointData()->AddArray(ids);
  particles->GetPointData()->AddArray(vector_array("velocity", P.velocity));
  particles->GetPointData()->AddArray(vector_array("angular_velocity", P.angular_velocity));
  particles->GetPointData()->SetActiveScalars("radius");
  const std::string pfile = "vtk/" + name + "_particles.vtp";
  write_polydata(particles, out_dir_ + "/" + pfile);

  // Contact network: one line per touching pair, sharing the particle points.
  const ContactStore& c = sim.contacts;
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkDoubleArray> fn, ft;
  fn->SetName("normal_force");
  ft->SetName("tangential_force");
  for (std::size_t k = 0; k < c.size(); ++k) {
    if (c.normal_force[k] <= 0.0) continue;
    const vtkIdType pts[2] = {static_cast<vtkIdType>(c.first[k]),
                              static_cast<vtkIdType>(c.second[k])};
    lines->InsertNextCell(2, pts);
    fn->InsertNextValue(c.normal_force[k]);
    ft->InsertNextValue(c.friction[k].shear_force.norm());
  }
  vtkNew<vtkPolyData> contacts;
  contacts->SetPoints(points);
  contacts->SetLines(lines);
  contacts->GetCellData()->AddArray(fn);
  contacts->GetCellData()->AddArray(ft);
  contacts->GetCellData()->SetActiveScalars("normal_force");
  const std::string cfile = "vtk/" + name + "_contacts.vtp";
  write_polydata(contacts, out_dir_ + "/" + cfile);

  entries_.push_back({sim.time, pfile, 0});
  entries_.push_back({sim.time, cfile, 1});

  // Liquid bridges: one line per meniscus, with force, volume and fused flag.
  if (sim.capillary) {
    const CapillaryState cs = capillary_state(sim, true);
    vtkNew<vtkCellArray> bridges;
    vtkNew<vtkDoubleArray> force, volume;
    vtkNew<vtkIntArray> fused;
    force->SetName("capillary_force");
    volume->SetName("volume");
    fused->SetName("fused");
    for (const MeniscusRecord& r : cs.records) {
      const vtkIdType pts[2] = {static_cast<vtkIdType>(r.first), static_cast<vtkIdType>(r.second)};
      bridges->InsertNextCell(2, pts);
      force->InsertNextValue(r.force);
      volume->InsertNextValue(r.volume);
      fused->InsertNextValue(r.fused);
    }
    vtkNew<vtkPolyData> menisci;
    menisci->SetPoints(points);
    menisci->SetLines(bridges);
    menisci->GetCellData()->AddArray(force);
    menisci->GetCellData()->AddArray(volume);
    menisci->GetCellData()->AddArray(fused);
    menisci->GetCellData()->SetActiveScalars("capillary_force");
    const std::string bfile = "vtk/" + name + "_bridges.vtp";
    write_polydata(menisci, out_dir_ + "/" + bfile);
    entries_.push_back({sim.time, bfile, 2});
  }
  write_collection();
}

void VtkSeriesWriter::write_collection() const {
  const std::string path = out_dir_ + "/run.pvd";
  const std::string part = path + ".part";
  std::ofstream f(part);
  f << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" "
       "byte_order=\"LittleEndian\">\n"
    << "  <Collection>\n";
  char buf[64];
  for (const Entry& e : entries_) {
    std::snprintf(buf, sizeof buf, "%.9e", e.time);
    f << "    <DataSet timestep=\"" << buf << "\" group=\"\" part=\"" << e.part << "\" file=\""
      << e.file << "\"/>\n";
  }
  f << "  </Collection>\n</VTKFile>\n";
  // Checked only after the close: the buffered tail is written (and can fail) there.
  f.close();
  commit_part(part, path, f ? "" : "write or close failed: " + std::string(std::strerror(errno)));
}

} // namespace pendular::io
