#pragma once
// ParaView output: per snapshot, vtk/<name>_particles.vtp (points with radius, velocity,
// angular velocity, id) and vtk/<name>_contacts.vtp (lines between touching centres with
// normal force and tangential force magnitude), written with VTK's XML writers; run.pvd
// indexes them by time. Every file is written under .part, checked complete and renamed;
// a failed write throws std::runtime_error naming the file and leaves no .part behind.
#include "engine/simulation.hpp"
#include <string>
#include <vector>

namespace pendular::io {

class VtkSeriesWriter {
public:
  explicit VtkSeriesWriter(std::string out_dir);
  void write(const Simulation& sim, const std::string& name);
  /// (Re)writes run.pvd with every snapshot written so far.
  void write_collection() const;

private:
  std::string out_dir_;
  struct Entry {
    double time;
    std::string file;
    int part;
  };
  std::vector<Entry> entries_;
};

} // namespace pendular::io
