// Aeroheating flown through the engine (docs/heating.md): the heat rate at every printed row
// against Chapman's equation by hand from that row's density and airspeed, the heat load against
// an independent quadrature of the printed heat rate, the loads carried across events, and a deck
// in English units. A ballistic entry over a sphere with an exponential atmosphere keeps every
// rate smooth, so the quadrature error is known to be tiny.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "fly_deck.hpp"
#include "openpost/core/units.hpp"

namespace openpost::sim {
namespace {

using test::at_event;
using test::fly_text;

constexpr double ft = 0.3048;                              // m, exact
constexpr double btu_ft2_s = 1055.05585262 / (ft * ft);    // W/m^2 per Btu/ft^2/s (IT Btu)

// Chapman's equation (Eq. V-23) as Detra, Kemp and Riddell give it, in Btu/ft^2/s with R_N in
// ft, rho_0 = 1.225 kg/m^3 and V_c = 26 000 ft/s (the defaults of RHOHT and VCHT).
double chapman_btu(double rho_kg_m3, double v_m_s, double rn_ft) {
  return 17600.0 / std::sqrt(rn_ft) * std::sqrt(rho_kg_m3 / 1.225) * std::pow(v_m_s / ft / 26000.0, 3.15);
}

struct Rows : TrajectoryObserver {
  std::vector<double> time, heat_rate, heat_load, density, airspeed;
  void row(const VariableValues& v, std::optional<double>) override {
    time.push_back(v[variable_id("TIME")]);
    heat_rate.push_back(v[variable_id("HEATRT")]);
    heat_load.push_back(v[variable_id("TLHEAT")]);
    density.push_back(v[variable_id("DENS")]);
    airspeed.push_back(v[variable_id("VELA")]);
  }
};

// A 0.5 m-nose ballistic entry at 7 km/s, -6 deg, from 100 km, over 240 s: the heat pulse peaks
// near 50 km altitude. `heating` is the first event's heating inputs.
std::string entry_deck(std::string_view heating, std::string_view later_events = "") {
  return fmt::format(R"($GENDAT
  PLANET = 'SPHERE', GRAV = 'POINT', ATMOS = 'EXPONENTIAL', RHO0 = 1.225, HSCALE = 7200.0,
  GCLAT = 0.0, LONG = 0.0, ALTITO = 100000.0, VELA = 7000.0, GAMMAA = -6.0, AZVELA = 90.0,
  WGTSG = 9806.65, SREF = 1.0, AERO = 'LIFTDRAG', CDT = 'CD',
  {}
  DT = 0.1, PRNC = 0.1, PRNT = 'TIME', 'HEATRT', 'TLHEAT', FESN = 3,
$END
{}
$GENDAT EVENT = 3, CRITR = 'TIME', VALUE = 240.0 $END
$TABLE NAME = 'CD', ARGS = 'MACH', X = 0.0, 50.0, F = 1.0, 1.0 $END
)",
                     heating, later_events);
}

TEST(HeatingFlight, HeatRateIsChapmansAtEveryRow) {
  Rows rows;
  const FlightResult result = fly_text(entry_deck("HEATOP = 'CHAPMAN', RNOSE = 0.5,"), &rows);
  ASSERT_EQ(result.end, FlightEnd::final_event) << result.reason;
  ASSERT_GT(rows.time.size(), 2000u);
  double peak = 0.0;
  for (std::size_t i = 0; i < rows.time.size(); ++i) {
    const double expected = chapman_btu(rows.density[i], rows.airspeed[i], 0.5 / ft) * btu_ft2_s;
    ASSERT_NEAR(rows.heat_rate[i], expected, 1e-12 * expected + 1e-300) << "t = " << rows.time[i];
    peak = std::max(peak, rows.heat_rate[i]);
  }
  EXPECT_GT(peak, 1e5);  // a real heat pulse (W/m^2), not a trajectory that misses the air
}

TEST(HeatingFlight, HeatLoadIsTheIntegralOfThePrintedHeatRate) {
  Rows rows;
  const FlightResult result = fly_text(entry_deck("HEATOP = 'CHAPMAN', RNOSE = 0.5,"), &rows);
  ASSERT_EQ(result.end, FlightEnd::final_event) << result.reason;
  // Composite Simpson over the printed rows (uniform 0.1 s; the event at 240 s is the last row).
  const std::size_t n = rows.time.size() - 1;
  ASSERT_EQ(n % 2, 0u);
  double simpson = rows.heat_rate[0] + rows.heat_rate[n];
  for (std::size_t i = 1; i < n; ++i) simpson += (i % 2 ? 4.0 : 2.0) * rows.heat_rate[i];
  simpson *= (rows.time[n] - rows.time[0]) / static_cast<double>(n) / 3.0;
  const double total = at_event(result, 1, "TLHEAT");
  EXPECT_EQ(total, rows.heat_load.back());
  // Simpson's error bound, (T/180) h^4 max|Q''''| with the pulse's time scale tau ~ 10 s
  // (Q'''' ~ Q_peak / tau^4, Q_peak = 4.5e6 W/m^2), is ~ 3e-10 of the load (1.8e8 J/m^2); RK4's
  // error in TLHEAT at the same step is of the same order. Measured 1.3e-12; 1e-9 allows both,
  // while a wrong integrand (a factor, a missing step) would be off by far more.
  EXPECT_NEAR(total, simpson, 1e-9 * simpson);
  EXPECT_GT(total, 1e8);  // J/m^2
}

TEST(HeatingFlight, HeatLoadsCarryAcrossEventsAndStandStillWithoutHeating) {
  const FlightResult result = fly_text(entry_deck("HEATOP = 'CHAPMAN', RNOSE = 0.5,",
                                                  "$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 60.0, HEATOP = 'NONE' $END"));
  ASSERT_EQ(result.end, FlightEnd::final_event) << result.reason;
  ASSERT_EQ(result.events.size(), 3u);
  const double at_60 = at_event(result, 1, "TLHEAT");
  EXPECT_GT(at_60, 0.0);
  EXPECT_EQ(at_event(result, 2, "TLHEAT"), at_60);  // nothing added while HEATOP = 'NONE'
  EXPECT_EQ(at_event(result, 2, "HEATRT"), 0.0);
  EXPECT_EQ(at_event(result, 0, "TLHEAT"), 0.0);
}

TEST(HeatingFlight, HeatingDoesNotChangeTheTrajectory) {
  const FlightResult heated = fly_text(entry_deck("HEATOP = 'TURBULENT',"));
  const FlightResult cold = fly_text(entry_deck(""));
  ASSERT_EQ(heated.end, FlightEnd::final_event) << heated.reason;
  ASSERT_EQ(cold.end, FlightEnd::final_event) << cold.reason;
  for (std::string_view name : {"XI", "YI", "ZI", "VXI", "VYI", "VZI"})
    EXPECT_EQ(at_event(heated, 1, name), at_event(cold, 1, name)) << name;
  EXPECT_GT(at_event(heated, 1, "TLHEAT"), 0.0);
  EXPECT_EQ(at_event(cold, 1, "TLHEAT"), 0.0);
}

TEST(HeatingFlight, EnglishDeckPrintsBtuPerSquareFootSecond) {
  // The same entry in English units: RNOSE in ft, the heat rate read back in Btu/ft^2/s.
  const FlightResult result = fly_text(R"($GENDAT
  UNITS = 'ENGLISH', PLANET = 'SPHERE', GRAV = 'POINT', ATMOS = 'EXPONENTIAL',
  GCLAT = 0.0, LONG = 0.0, ALTITO = 200000.0, VELA = 23000.0, GAMMAA = -2.0, AZVELA = 90.0,
  HEATOP = 'CHAPMAN', RNOSE = 1.5, FESN = 2,
$END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 10.0 $END
)");
  ASSERT_EQ(result.end, FlightEnd::final_event) << result.reason;
  EXPECT_EQ(deck_unit(Dimension::heat_flux, UnitSystem::english).symbol, "BTU/ft^2/s");
  EXPECT_EQ(deck_unit(Dimension::heat_load, UnitSystem::english).symbol, "BTU/ft^2");
  const double rho = at_event(result, 1, "DENS"), v = at_event(result, 1, "VELA");
  const double printed = from_si(at_event(result, 1, "HEATRT"), Dimension::heat_flux, UnitSystem::english);
  const double expected = chapman_btu(rho, v, 1.5);
  EXPECT_NEAR(printed, expected, 1e-12 * expected);
}

}  // namespace
}  // namespace openpost::sim
