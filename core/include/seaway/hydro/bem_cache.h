#pragma once
// Panel-method coefficients of a ship, cached by mesh and frequency set so a case does not
// recompute them. The key is a 64-bit FNV-1a hash of the wetted mesh (vertex coordinates and
// faces), the frequencies, headings, density, gravity, reference point, lid settings and a
// format version. Files go to $SEAWAY_CACHE_DIR, else $XDG_CACHE_HOME/seaway, else
// ~/.cache/seaway, as bem-<key>.txt (all values at 17 significant digits, written under a
// temporary name and renamed); a folder that cannot be written just means no cache.

#include <string>
#include <vector>

#include "seaway/geometry/mesh.h"
#include "seaway/hydro/bem.h"
#include "seaway/hydro/panel_pressure.h"
#include "seaway/hydro/wamit.h"

namespace seaway::hydro {

struct CachedCoefficients {
  CoefficientDatabase database;  // with the scattering part
  std::string cacheFile;         // empty when no cache folder could be used
  bool fromCache = false;
  double solveSeconds = 0.0;  // wall time of the solve (0 when read from the cache)
};

std::string bemCacheFolder();
std::string bemCacheKey(const geometry::Mesh& wetted, const std::vector<double>& omegas,
                        const std::vector<double>& headings, const BemOptions& options);

// Reads the cached coefficients or solves and caches them. The restoring matrix is not part
// of the panel solve and is left zero.
CachedCoefficients cachedBem(const geometry::Mesh& wetted, const std::vector<double>& omegas,
                             const std::vector<double>& headings, const BemOptions& options);

// The coefficients of the parts of the wetted hull aft of each cut (hydro/section_loads.h,
// partDatabases): read from the cache or solved (the panel method with its panel potentials)
// and cached, one file per part (bem-<key>-part<k>.txt, the key that of the panel method's
// problem with the cuts' stations, neutral axis and axes). solveSeconds as cachedBem.
struct CachedParts {
  std::vector<CoefficientDatabase> parts;
  bool fromCache = false;
  double solveSeconds = 0.0;
};
CachedParts cachedPartDatabases(const geometry::Mesh& wetted, const std::vector<double>& omegas,
                                const std::vector<double>& headings, const BemOptions& options,
                                const std::vector<double>& stations, double neutralAxisZ,
                                const Mat3& bodyAxes);

// The panels' radiation and scattering pressures (hydro/panel_pressure.h, panelPressureTable):
// read from the cache or solved (the panel method with its panel potentials) and cached as
// bem-<key>-panels.bin (binary doubles, the key that of the panel method's problem; a file of
// another key, cut short or damaged, whose trailing FNV-1a hash does not match, is solved again
// and replaced). The S175 sample's (854 faces, 25 frequencies, 24 headings) is 10 MB.
struct CachedPanelTable {
  PanelPressureTable table;
  std::string cacheFile;
  bool fromCache = false;
  double solveSeconds = 0.0;
};
CachedPanelTable cachedPanelPressureTable(const geometry::Mesh& wetted,
                                          const std::vector<double>& omegas,
                                          const std::vector<double>& headings,
                                          const BemOptions& options);

}  // namespace seaway::hydro
