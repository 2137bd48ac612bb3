#pragma once
// The $MONTE group (DECK.md section 7, docs/montecarlo.md): Monte Carlo dispersions and sweeps of
// any input a search may vary, and the outputs recorded of each sample.

#include <array>
#include <string_view>

#include "openpost/input/catalog/catalog_common.hpp"

namespace openpost::input::catalog {

inline constexpr std::array<std::string_view, 4> kDispersionTypes = {"NORMAL", "UNIFORM", "TNORMAL", "GRID"};

inline constexpr std::size_t kMaxDispersions = 100;      // DISVR; DISCOR is kMaxDispersions square
inline constexpr std::size_t kMaxMonteOutputs = 200;     // MCVR, as many as a print list
inline constexpr double kMaxSamples = 100'000'000;       // NSAMP times the grids' product

inline constexpr auto kDispersionInputs = std::to_array<InputSpec>({
    typed_input("NSAMP", V::integer).in(G::monte).at(S::group).within(1.0, kMaxSamples).defaults("1")
        .about("monte", "samples drawn (with GRID dispersions: at each point of the grid)"),
    typed_input("SEED", V::integer).in(G::monte).at(S::group).within(0.0, 4294967295.0).defaults("1")
        .about("monte", "seed of the random draws: sample i is a function of (SEED, i) only"),
    typed_input("DISVR", V::input_name).in(G::monte).at(S::group).array(kMaxDispersions)
        .about("monte", "dispersed inputs: $GENDAT inputs, possibly indexed ('PITPC(2)'), as INDVR writes them"),
    real_input("DISEV").in(G::monte).at(S::group).array(kMaxDispersions).defaults("1.0")
        .about("monte", "the event whose input DISVR(i) is"),
    typed_input("DISTYP", V::choice).in(G::monte).at(S::group).one_of(kDispersionTypes).array(kMaxDispersions)
        .defaults("'NORMAL'")
        .about("monte", "distribution of DISVR(i): NORMAL (DISSIG about the nominal), UNIFORM (DISMIN to DISMAX), TNORMAL (normal cut to DISMIN, DISMAX), GRID (NGRID points from DISMIN to DISMAX)"),
    real_input("DISSIG").in(G::monte).at(S::group).dimension_of("DISVR").at_least(0.0).array(kMaxDispersions)
        .about("monte", "standard deviation of a NORMAL or TNORMAL DISVR(i), about the deck's value"),
    real_input("DISMIN").in(G::monte).at(S::group).dimension_of("DISVR").array(kMaxDispersions)
        .about("monte", "lower end of a UNIFORM, TNORMAL or GRID DISVR(i)"),
    real_input("DISMAX").in(G::monte).at(S::group).dimension_of("DISVR").array(kMaxDispersions)
        .about("monte", "upper end of a UNIFORM, TNORMAL or GRID DISVR(i)"),
    typed_input("NGRID", V::integer).in(G::monte).at(S::group).within(2.0, 100000.0).array(kMaxDispersions)
        .about("monte", "points of a GRID DISVR(i), DISMIN and DISMAX included; several grids make their product"),
    real_input("DISCOR").in(G::monte).at(S::group).within(-1.0, 1.0).matrix(kMaxDispersions, kMaxDispersions)
        .about("monte", "correlation of the NORMAL and TNORMAL DISVR(i) and DISVR(k) (DISCOR(i,k); symmetric, unit diagonal; default 0)"),
    typed_input("MCVR", V::variable).in(G::monte).at(S::group).array(kMaxMonteOutputs)
        .about("monte", "the variables recorded of each sample"),
    real_input("MCEV").in(G::monte).at(S::group).array(kMaxMonteOutputs)
        .about("monte", "the event at which MCVR(j) is recorded (default: where the trajectory ended)"),
    typed_input("RETARG", V::logical).in(G::monte).at(S::group).defaults(".FALSE.")
        .about("monte", "re-run the deck's $SEARCH for each sample (closed-loop dispersions) and record whether it converged"),
});

}  // namespace openpost::input::catalog
