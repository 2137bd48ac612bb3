#pragma once
// Inputs changed from the command line: `openpost run DECK --set NAME[@EVENT]=VALUE` (and `check`),
// each as if the deck's group had said NAME = VALUE (docs/deck-reference.md, "Overrides"):
//   --set DT=0.5                  the first $GENDAT (event 1)
//   --set 'PITPC(2)@3=1.5'        element 2 of PITPC in the $GENDAT of event 3
//   --set NSAMP=100               a $SEARCH or $MONTE input, in its group
// The value is written as in a deck, in the deck's units; it replaces the element the group gave
// (or adds it), and the deck is then bound and checked as written, so a bad override is a deck
// error located in its own text ("--set 'DT=-1'":1:4).

#include <span>
#include <string>

#include "openpost/core/diagnostic.hpp"
#include "openpost/input/namelist.hpp"

namespace openpost::input {

void apply_overrides(NamelistFile& file, std::span<const std::string> overrides, Diagnostics& out);

}  // namespace openpost::input
