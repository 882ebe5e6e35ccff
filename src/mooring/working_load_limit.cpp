#include "moorspec/mooring/working_load_limit.hpp"

namespace moorspec {

const char* to_string(LineMaterial material) {
  switch (material) {
    case LineMaterial::steel_wire: return "steel_wire";
    case LineMaterial::synthetic: return "synthetic";
    case LineMaterial::unspecified: break;
  }
  return "unspecified";
}

bool parse_line_material(const std::string& word, LineMaterial* material) {
  for (LineMaterial m : {LineMaterial::steel_wire, LineMaterial::synthetic, LineMaterial::unspecified})
    if (word == to_string(m)) {
      *material = m;
      return true;
    }
  return false;
}

WorkingLoadLimit working_load_limit(LineMaterial material) {
  WorkingLoadLimit w;
  w.material = to_string(material);
  w.source = "OCIMF Mooring Equipment Guidelines, 4th edition (MEG4), 2018";
  w.clause = "working load limit as a fraction of the ship design MBL";
  switch (material) {
    case LineMaterial::steel_wire: w.fraction_of_mbl = 0.55; break;
    case LineMaterial::synthetic: w.fraction_of_mbl = 0.50; break;
    case LineMaterial::unspecified:
      w.fraction_of_mbl = 0.50;
      w.note = "material not stated in the design: held to the stricter synthetic-rope limit";
      break;
  }
  return w;
}

}  // namespace moorspec
