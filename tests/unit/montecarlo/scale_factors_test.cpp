// The models' scale factors (ATMSCL, WNDSCL, CDSCL, CLSCL, CYSCL, CASCL, CNSCL, THRSCL, ISPSCL) are
// inputs a $MONTE disperses like any other: one sample sets each at its event, and the variables
// it multiplies are that multiple of the nominal's at the same state (event 1, or with constant
// tables at event 2); a draw <= 0 fails its sample with the model's message.
#include <gtest/gtest.h>

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "openpost/core/diagnostic.hpp"
#include "openpost/input/deck_reader.hpp"
#include "openpost/input/monte_definition.hpp"
#include "openpost/montecarlo/sample_flight.hpp"

namespace openpost::montecarlo {
namespace {

// A powered, lifting vehicle in a north wind over a still sphere; AXIALNORMAL from event 2.
constexpr const char* kDeck = R"($GENDAT
  PLANET = 'SPHERE', OMEGA = 0.0, GRAV = 'POINT', ATMOS = 'US1976',
  GDLAT = 0.0, LONG = 0.0, ALTITO = 10000.0, VELR = 200.0, AZVELR = 90.0,
  WGTSG = 1.0E4, WPROPI = 5.0E3, TVAC = 2.0E4, ISPV = 300.0,
  AERO = 'LIFTDRAG', SREF = 1.0, CDT = 'CD0', CLT = 'CL0', CYT = 'CY0', ALPHA = 2.0,
  WINDN = 'WN', FESN = 2,
$END
$GENDAT EVENT = 2, CRITR = 'TIME', VALUE = 1.0, AERO = 'AXIALNORMAL', CAT = 'CA0', CNT = 'CN0' $END
$TABLE NAME = 'CD0', ARGS = 'MACH', X = 0.0, F = 0.25 $END
$TABLE NAME = 'CL0', ARGS = 'MACH', X = 0.0, F = 0.5 $END
$TABLE NAME = 'CY0', ARGS = 'MACH', X = 0.0, F = 0.125 $END
$TABLE NAME = 'CA0', ARGS = 'MACH', X = 0.0, F = 0.3 $END
$TABLE NAME = 'CN0', ARGS = 'MACH', X = 0.0, F = 0.6 $END
$TABLE NAME = 'WN', ARGS = 'ALTITO', X = 0.0, F = 8.0 $END
$MONTE
  DISVR = 'ATMSCL', 'WNDSCL', 'CDSCL', 'CLSCL', 'CYSCL', 'THRSCL', 'ISPSCL', 'CASCL', 'CNSCL',
  DISEV = 1, 1, 1, 1, 1, 1, 1, 2, 2,
  DISTYP = 9*'UNIFORM', DISMIN = 9*0.5, DISMAX = 9*2.0,
  MCVR = 'DENS', 'WZI', 'CD', 'CL', 'CY', 'THRUST', 'WDOT', 'CA', 'CN',
  MCEV = 1, 1, 1, 1, 1, 1, 1, 2, 2,
$END
)";

input::Deck read_deck() {
  Diagnostics diagnostics;
  std::optional<input::Deck> deck = input::read_deck_text(kDeck, "scale_factors.deck", diagnostics);
  for (const Diagnostic& d : diagnostics.items()) ADD_FAILURE() << format_diagnostic(d);
  if (!deck) throw std::runtime_error("the scale-factor deck does not read");
  return std::move(*deck);
}

SampleOutcome fly(const input::Deck& deck, const input::MonteDefinition& m, std::vector<double> values) {
  return fly_sample(deck, m, SampleInputs{std::move(values), std::nullopt}, {});
}

TEST(ScaleFactors, EachMultipliesItsModelsOutputWhenDispersed) {
  const input::Deck deck = read_deck();
  const input::MonteDefinition m = input::monte_definition(deck);
  ASSERT_EQ(m.dispersions.size(), 9u);
  const SampleOutcome nominal = fly(deck, m, std::vector<double>(9, 1.0));
  ASSERT_EQ(nominal.status, SampleStatus::done) << nominal.reason;
  const std::vector<double> k = {2.0, 0.5, 1.5, 0.75, 1.25, 1.1, 1.25, 0.8, 1.2};
  const SampleOutcome sample = fly(deck, m, k);
  ASSERT_EQ(sample.status, SampleStatus::done) << sample.reason;
  ASSERT_EQ(sample.outputs_si.size(), 9u);
  // DENS, WZI (the north wind at latitude 0), CD, CL, CY, THRUST (AE = 0): k times the nominal.
  for (std::size_t j = 0; j < 6; ++j) {
    EXPECT_NE(nominal.outputs_si[j], 0.0) << m.dispersions[j].name;
    EXPECT_DOUBLE_EQ(sample.outputs_si[j], k[j] * nominal.outputs_si[j]) << m.dispersions[j].name;
  }
  EXPECT_DOUBLE_EQ(nominal.outputs_si[1], 8.0);
  EXPECT_DOUBLE_EQ(nominal.outputs_si[5], 2.0e4);
  // WDOT: the flow times THRSCL / ISPSCL; CA, CN at event 2: the constant tables times CASCL, CNSCL.
  EXPECT_DOUBLE_EQ(sample.outputs_si[6], 1.1 / 1.25 * nominal.outputs_si[6]);
  EXPECT_DOUBLE_EQ(nominal.outputs_si[6], -2.0e4 / 300.0);
  EXPECT_DOUBLE_EQ(sample.outputs_si[7], 0.8 * 0.3);
  EXPECT_DOUBLE_EQ(sample.outputs_si[8], 1.2 * 0.6);
}

TEST(ScaleFactors, ADrawThatIsNotPositiveFailsItsSample) {
  const input::Deck deck = read_deck();
  const input::MonteDefinition m = input::monte_definition(deck);
  // The model that refuses it names the input (the wind, its setting).
  const std::vector<std::string> named = {"ATMSCL", "scale", "CDSCL", "CLSCL", "CYSCL",
                                          "THRSCL", "ISPSCL", "CASCL", "CNSCL"};
  for (std::size_t i = 0; i < m.dispersions.size(); ++i) {
    std::vector<double> values(9, 1.0);
    values[i] = i % 2 == 0 ? -0.5 : 0.0;
    const SampleOutcome o = fly(deck, m, values);
    EXPECT_EQ(o.status, SampleStatus::failed) << m.dispersions[i].name;
    EXPECT_NE(o.reason.find(named[i]), std::string::npos) << o.reason;
  }
}

}  // namespace
}  // namespace openpost::montecarlo
