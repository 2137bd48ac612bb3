#pragma once
// The groups of outputs evaluate_auxiliary (equations_of_motion.hpp) computes: a caller asks for
// those it reads, so a step that only watches an orbital criterion computes only the conic.

namespace openpost::dynamics {

struct AuxiliaryGroups {
  bool position = false;  // GDLAT GCLAT LONG LONGI (Eqs. IV-1, VII-7)
  bool heading = false;   // GAMMAI AZVELI GAMMAR AZVELR GAMMAA AZVELA (Eq. VII-7)
  bool orbit = false;     // the "orbit" category: conic elements, ALTA, ALTP (Eq. VII-1)
  bool apsides = false;   // ALTA and ALTP alone (orbit::apsides): a step watching only them
  bool range = false;     // DPRNG1 (p. VII-2), DWNRNG CRSRNG (Eqs. VII-3 to VII-6)
  bool attitude = false;  // the unsteered attitude angles the derivative leaves (Eqs. VII-8 to VII-10, V-20)
  bool geodesic = false;  // GDSRNG GDSAZ (GeographicLib)
  bool tracking = false;  // the "tracking" category (Eqs. VII-14 to VII-24)
  bool impact = false;    // the "impact" category (Eqs. VII-25 to VII-27)
  bool sun = false;       // the "sun" category (Eqs. VII-31 to VII-36)
  bool target = false;    // the target vehicle's conic, position and relative state (Eq. VII-37)
  bool attitude_rates = false;  // the attitude angles' rates, and the body rates of angular steering (VII-11 to VII-13)
  bool velocity_margin = false;  // DVMAR DVREQ DVEXC (Eqs. VII-29, VII-30), from the forces' ISPV
  bool frames = false;  // the "frames" category: [IG] [IL] [IP] [GA] [LB] [RB] element by element (Eqs. III-2 to III-11)

  [[nodiscard]] static constexpr AuxiliaryGroups all() {
    return {true, true, true, true, true, true, true, true, true, true, true, true, true, true};
  }
  // What every printed row and event computes, whatever the deck reads: the cheap groups.
  [[nodiscard]] static constexpr AuxiliaryGroups every_row() {
    return {true, true, true, true, true, true, false, false, false, false, false, false, true, false};
  }
  [[nodiscard]] constexpr bool any() const {
    return position || heading || orbit || apsides || range || attitude || geodesic || tracking || impact || sun ||
           target || attitude_rates || velocity_margin || frames;
  }
  constexpr AuxiliaryGroups& operator|=(const AuxiliaryGroups& other) {
    position = position || other.position;
    heading = heading || other.heading;
    orbit = orbit || other.orbit;
    apsides = apsides || other.apsides;
    range = range || other.range;
    attitude = attitude || other.attitude;
    geodesic = geodesic || other.geodesic;
    tracking = tracking || other.tracking;
    impact = impact || other.impact;
    sun = sun || other.sun;
    target = target || other.target;
    attitude_rates = attitude_rates || other.attitude_rates;
    velocity_margin = velocity_margin || other.velocity_margin;
    frames = frames || other.frames;
    return *this;
  }
};

}  // namespace openpost::dynamics
