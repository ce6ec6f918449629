#pragma once
// A run's scenes as a ParaView time series: per frame one VTK XML unstructured grid (.vtu) per
// mesh of the scene (view/run_scene.h: the hull with its total pressure of the chosen level,
// kPa at the vertices, dry panels zero; the wave surface with its elevation, m; appendages,
// wakes, the water on deck with their fields), in the earth frame (z up, origin in the mean
// free surface), and a collection (.pvd) naming each file by its time and part. Each file is
// written under a temporary name and renamed; the collection is rewritten after every frame,
// so a run stopped early (or killed) leaves a collection of the frames written.

#include <string>
#include <vector>

#include "seaway/scene/scene.h"

namespace seaway::view {

class ParaviewSeries {
 public:
  // folder: created if missing (InputError naming `key` when it cannot be, or is a file);
  // the collection is folder/<name>.pvd, the frames folder/<name>_<part>_<frame>.vtu.
  ParaviewSeries(const std::string& folder, const std::string& name,
                 const std::string& key = "--pvd");
  // Writes the scene's meshes at time t (s) and the collection so far.
  void add(double t, const scene::Scene& scene);
  int frames() const { return m_frames; }
  const std::string& collection() const { return m_collection; }

 private:
  struct Entry {
    double t = 0.0;
    int part = 0;
    std::string file;  // relative to the folder
    std::string name;  // the mesh's
  };
  std::string m_folder, m_name, m_collection;
  std::vector<Entry> m_entries;
  int m_frames = 0;
};

}  // namespace seaway::view
