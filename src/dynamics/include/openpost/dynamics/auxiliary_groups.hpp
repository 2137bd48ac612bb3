#pragma once
// The groups of outputs evaluate_auxiliary (equations_of_motion.hpp) computes: a caller asks for
// those it reads, so a step that only watches an orbital criterion computes only the conic.

namespace openpost::dynamics {

struct AuxiliaryGroups {
  bool position = false;  // GDLAT GCLAT LONG LONGI (Eqs. IV-1, VII-7)
  bool heading = false;   // GAMMAI AZVELI GAMMAR AZVELR GAMMAA AZVELA (Eq. VII-7)
  bool orbit = false;     // the "orbit" category: conic elements, ALTA, ALTP (Eq. VII-1)
  bool apsides = false;   // ALTA and ALTP alone (orbit::apsides): a step watching only them
  bool range = false;     // the "range" category: DPRNG1 (p. VII-2)
  bool attitude = false;  // the unsteered attitude angles the derivative leaves (Eqs. VII-8 to VII-10, V-20)

  [[nodiscard]] static constexpr AuxiliaryGroups all() { return {true, true, true, true, true, true}; }
  [[nodiscard]] constexpr bool any() const { return position || heading || orbit || apsides || range || attitude; }
  constexpr AuxiliaryGroups& operator|=(const AuxiliaryGroups& other) {
    position = position || other.position;
    heading = heading || other.heading;
    orbit = orbit || other.orbit;
    apsides = apsides || other.apsides;
    range = range || other.range;
    attitude = attitude || other.attitude;
    return *this;
  }
};

}  // namespace openpost::dynamics
