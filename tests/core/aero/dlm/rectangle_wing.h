// The DLM tests' rectangular wing: a uniform beam of chord `chord` [m] on a semispan
// [m], 12 elements, 4 modes, no flap (tests add one where they need it).
#pragma once

#include "core/structure/wing_structure.h"

namespace aeromu::dlm::testing {

inline structure::WingStructure Rectangle(double semispan, double chord) {
  structure::WingStructure w;
  w.semispan = semispan;
  w.elements = 12;
  w.modes = 4;
  structure::Station s;
  s.chord = chord;
  s.elastic_axis = 0.4;
  s.mass_axis = 0.45;
  s.mass = 2.0;
  s.inertia = 0.03;
  s.EI = 50.0;
  s.GJ = 30.0;
  structure::Station t = s;
  t.y = semispan;
  w.stations = {s, t};
  return w;
}

}  // namespace aeromu::dlm::testing
