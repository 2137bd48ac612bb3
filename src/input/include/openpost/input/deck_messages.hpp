#pragma once
// The catalog of deck binding and validation messages (STYLE.md P10). Identifiers are stable:
// tests and users rely on them. docs/messages.md lists them all.

#include <array>

#include "openpost/core/diagnostic.hpp"

namespace openpost::input::messages {

using S = Severity;

// ---- files and groups
inline constexpr MessageSpec kDeckUnreadable{"DECK_UNREADABLE", S::error, "cannot open the deck: {}"};
inline constexpr MessageSpec kDeckTooLarge{"DECK_TOO_LARGE", S::error, "the deck is larger than {} MiB"};
inline constexpr MessageSpec kDeckTooManyGroups{"DECK_TOO_MANY_GROUPS", S::error,
                                                "the deck has more than {} groups: ${} here and what follows are not read"};
inline constexpr MessageSpec kDeckPathNotUtf8{"DECK_PATH_NOT_UTF8", S::warning,
                                              "the deck's path is not UTF-8: summary.json writes U+FFFD for each byte that is not"};
inline constexpr MessageSpec kDeckEmpty{"DECK_NO_GENDAT", S::error, "the deck has no $GENDAT group"};
inline constexpr MessageSpec kUnknownGroup{"UNKNOWN_GROUP", S::error, "unknown group ${}"};
inline constexpr MessageSpec kMonteRepeated{"MONTE_REPEATED", S::error, "a deck has at most one $MONTE group"};
inline constexpr MessageSpec kSearchRepeated{"SEARCH_REPEATED", S::error, "a deck has at most one $SEARCH group"};
// ---- one assignment
inline constexpr MessageSpec kUnknownInput{"UNKNOWN_INPUT", S::error, "unknown input {} in {}"};
inline constexpr MessageSpec kInputInOtherGroup{"INPUT_IN_OTHER_GROUP", S::error, "{} is an input of {}, not of {}"};
inline constexpr MessageSpec kNotAnArray{"NOT_AN_ARRAY", S::error, "{} is a single value, not an array"};
inline constexpr MessageSpec kSubscriptCount{"SUBSCRIPT_COUNT", S::error, "{} takes {} subscript(s), {} given"};
inline constexpr MessageSpec kSubscriptOutOfRange{"SUBSCRIPT_OUT_OF_RANGE", S::error, "{} has no element {}"};
inline constexpr MessageSpec kTooManyValues{"TOO_MANY_VALUES", S::error, "more than {} values given for {}, which has room for {} from element {}"};
inline constexpr MessageSpec kWrongType{"WRONG_TYPE", S::error, "{} wants {}, not {}"};
inline constexpr MessageSpec kNotAnInteger{"NOT_AN_INTEGER", S::error, "{} wants a whole number, not {}"};
inline constexpr MessageSpec kUnknownChoice{"UNKNOWN_CHOICE", S::error, "'{}' is not a value of {}"};
inline constexpr MessageSpec kUnknownVariable{"UNKNOWN_VARIABLE", S::error, "'{}' is not a variable of the dictionary"};
inline constexpr MessageSpec kPeakOfPeak{"PEAK_OF_PEAK", S::error, "'{}' is a peak of a peak: a peak follows a variable"};
inline constexpr MessageSpec kPeakEventUnknown{"PEAK_EVENT_UNKNOWN", S::error,
                                               "'{}' follows the peak since event {:g}, which the deck does not define"};
inline constexpr MessageSpec kVardefNameMissing{"VARDEF_NAME_MISSING", S::error, "the $VARDEF has no NAME"};
inline constexpr MessageSpec kVardefExprMissing{"VARDEF_EXPR_MISSING", S::error, "the $VARDEF of '{}' has no EXPR"};
inline constexpr MessageSpec kVardefNameInvalid{"VARDEF_NAME_INVALID", S::error, "'{}' cannot name a user variable: {}"};
inline constexpr MessageSpec kVardefSyntax{"VARDEF_SYNTAX", S::error,
                                           "the EXPR of '{}' is not an expression: {} (at character {})"};
inline constexpr MessageSpec kVardefUnknownOperand{"VARDEF_UNKNOWN_NAME", S::error,
                                                   "the EXPR of '{}' names '{}', which is not a variable"};
inline constexpr MessageSpec kVardefCycle{"VARDEF_CYCLE", S::error, "'{}' depends on itself: {}"};
inline constexpr MessageSpec kVardefUnit{"VARDEF_UNKNOWN_UNIT", S::error, "UNIT = '{}' of '{}' is not a unit OpenPOST knows"};
inline constexpr MessageSpec kTooManyDeckVariables{
    "DECK_TOO_MANY_VARIABLES", S::error,
    "'{}' would be one more peak or user variable than the {} that one program run can hold"};
inline constexpr MessageSpec kUnknownInputName{"UNKNOWN_INPUT_NAME", S::error, "'{}' is not a $GENDAT input that can be varied"};
inline constexpr MessageSpec kOutOfRange{"OUT_OF_RANGE", S::error, "{} = {} is out of range"};
inline constexpr MessageSpec kDuplicateAssignment{"DUPLICATE_ASSIGNMENT", S::warning,
                                                  "{} is set twice in this group; the later value is used"};
inline constexpr MessageSpec kFirstEventOnly{"FIRST_EVENT_ONLY", S::error, "{} can be set only in the first $GENDAT"};
// ---- events
inline constexpr MessageSpec kEventMissing{"EVENT_MISSING", S::error, "this $GENDAT does not say which EVENT it is"};
inline constexpr MessageSpec kEventNotIncreasing{"EVENT_NOT_INCREASING", S::error,
                                                 "event {} does not follow event {}: event numbers must increase"};
inline constexpr MessageSpec kTimeNeverReached{"EVENT_TIME_NEVER_REACHED", S::error,
                                              "event {} waits for {} = {} s, which is never reached: it starts at 0 and only grows"};
inline constexpr MessageSpec kCriterionMissing{"CRITERION_MISSING", S::error, "event {} has no criterion (CRITR)"};
inline constexpr MessageSpec kValueMissing{"VALUE_MISSING", S::error, "event {} has a criterion but no VALUE"};
inline constexpr MessageSpec kFirstEventCriterion{"FIRST_EVENT_CRITERION", S::error,
                                                  "the first event is the start of the trajectory: it takes no {}"};
inline constexpr MessageSpec kRepeatIncomplete{"REPEAT_INCOMPLETE", S::error, "repeating event {} needs {}"};
inline constexpr MessageSpec kRepeatOnlyForRepeating{"REPEAT_NOT_REPEATING", S::error,
                                                     "{} is set but event {} is not EVTYPE = 'REPEATING'"};
inline constexpr MessageSpec kFesnMissing{"FESN_MISSING", S::error, "the final event number FESN is not set"};
inline constexpr MessageSpec kFesnNoSuchEvent{"FESN_NO_SUCH_EVENT", S::error, "FESN = {} is not the number of any event"};
// "The program requires that each problem have a minimum of two events" (manual p. VI-2).
inline constexpr MessageSpec kFesnFirstEvent{"FESN_FIRST_EVENT", S::error,
                                             "FESN = {} is the first event: a problem needs a final event after it"};
// ---- initial conditions
inline constexpr MessageSpec kPositionMissing{"POSITION_MISSING", S::error, "the initial position is not given"};
inline constexpr MessageSpec kPositionConflict{"POSITION_CONFLICT", S::error, "the initial position is given twice: {} and {}"};
inline constexpr MessageSpec kPositionIncomplete{"POSITION_INCOMPLETE", S::error, "the initial position needs {}"};
inline constexpr MessageSpec kVelocityMissing{"VELOCITY_MISSING", S::error, "the initial velocity is not given"};
inline constexpr MessageSpec kVelocityConflict{"VELOCITY_CONFLICT", S::error, "the initial velocity is given twice: {} and {}"};
inline constexpr MessageSpec kVelocityIncomplete{"VELOCITY_INCOMPLETE", S::error, "the initial velocity needs {}"};
// ---- auxiliary calculations
inline constexpr MessageSpec kRangeEventMissing{"RANGE_NO_SUCH_EVENT", S::error, "RNGEVT = {}: no event has that number"};
inline constexpr MessageSpec kEpochMalformed{"EPOCH_MALFORMED", S::error,
                                             "EPOCH = '{}' is not a UTC date and time of the calendar"};
inline constexpr MessageSpec kEpochWithSunAngles{"EPOCH_WITH_SUN_ANGLES", S::error,
                                                 "{} is given with EPOCH, which sets GHA, GHAS and DECS itself"};
inline constexpr MessageSpec kTargetConflict{"TARGET_STATE_CONFLICT", S::error,
                                             "the target vehicle's initial state is given twice: {} and {}"};
inline constexpr MessageSpec kTargetIncomplete{"TARGET_STATE_INCOMPLETE", S::error,
                                               "the target vehicle's initial state needs {}"};
// {0} the input set, {1} RE, {2} RP (deck units), {3} the flattening
inline constexpr MessageSpec kSphereMadeOblate{
    "PLANET_SPHERE_NOT_ROUND", S::warning,
    "PLANET = 'SPHERE' with {0} given alone is no sphere: RE = {1}, RP = {2}, an ellipsoid of flattening {3:.3g}"};
// ---- tables
inline constexpr MessageSpec kTableUndefined{"TABLE_UNDEFINED", S::error, "no $TABLE is named '{}'"};
inline constexpr MessageSpec kTableDuplicate{"TABLE_DUPLICATE", S::error, "a $TABLE named '{}' is already defined at line {}"};
inline constexpr MessageSpec kTableUnused{"TABLE_UNUSED", S::warning, "defined but no input uses it"};
inline constexpr MessageSpec kTableRequired{"TABLE_INPUT_MISSING", S::error, "this $TABLE has no {}"};
inline constexpr MessageSpec kTableDimensionConflict{"TABLE_DIMENSION_CONFLICT", S::error,
                                                     "$TABLE '{}' gives a {} for {} but a {} for {}"};
inline constexpr MessageSpec kAeroTablesMissing{"AERO_TABLES_MISSING", S::error, "AERO = '{}' needs the coefficient tables {}"};
inline constexpr MessageSpec kJettisonTwice{"JETTISON_GIVEN_TWICE", S::error,
                                           "the jettison weight is given twice at this event"};
inline constexpr MessageSpec kJettisonEventMissing{"JETTISON_EVENT_MISSING", S::error,
                                                   "JETPRP = 'EVENT' needs the event whose propellant is jettisoned"};
inline constexpr MessageSpec kImpulseGivenTwice{"IMPULSE_GIVEN_TWICE", S::error,
                                                "the impulse is given twice at this event"};
inline constexpr MessageSpec kImpulseIspMissing{"IMPULSE_ISP_MISSING", S::error,
                                                "an impulse ({}) needs its specific impulse ISPDV"};
inline constexpr MessageSpec kJettisonEventInvalid{
    "JETTISON_EVENT_INVALID", S::error,
    "JETPEV = {} at event {}: it must name an earlier event, with JETPRP = 'EVENT'"};
inline constexpr MessageSpec kTableElementsMissing{"TABLE_ELEMENTS_MISSING", S::error,
                                                  "table '{}': {}({}) is not given, but later elements up to {} are"};
inline constexpr MessageSpec kAeroReferenceAreaMissing{"AERO_REFERENCE_AREA_MISSING", S::error,
                                                       "AERO = '{}' needs a reference area SREF > 0 ({})"};
// ---- environment
inline constexpr MessageSpec kModelInputMissing{"MODEL_INPUT_MISSING", S::error, "{} = '{}' needs {}"};
inline constexpr MessageSpec kWindFormConflict{"WIND_FORM_CONFLICT", S::error,
                                               "the wind is given twice: as components ({}) and as speed and azimuth ({})"};
inline constexpr MessageSpec kWindIncomplete{"WIND_INCOMPLETE", S::error, "{} is given without {}"};
inline constexpr MessageSpec kTableArgument{"TABLE_ARGUMENT", S::error, "$TABLE '{}' is used as {}, whose argument must be {}"};
// ---- search
inline constexpr MessageSpec kSearchNoVariables{"SEARCH_NO_INDEPENDENT", S::error, "the $SEARCH has no independent variable (INDVR)"};
inline constexpr MessageSpec kSearchIncomplete{"SEARCH_INCOMPLETE", S::error, "{}({}) is set but {}({}) is not"};
inline constexpr MessageSpec kSearchNoSuchEvent{"SEARCH_NO_SUCH_EVENT", S::error, "{} = {}: no event has that number"};
inline constexpr MessageSpec kSearchNoObjective{"SEARCH_OBJECTIVE_INCOMPLETE", S::error, "{} is set but {} is not"};
inline constexpr MessageSpec kSearchNoStartValue{"SEARCH_NO_START_VALUE", S::error,
                                                 "INDVR({}) = '{}' has no value at event {} and no U({}) is given"};
inline constexpr MessageSpec kSearchValueOutOfRange{"SEARCH_VALUE_OUT_OF_RANGE", S::error,
                                                  "{}({}) = {} is outside the range of {}, the input INDVR({}) varies"};
inline constexpr MessageSpec kSearchPerturbationNotPositive{"SEARCH_PERTURBATION_NOT_POSITIVE", S::error,
                                                           "PERT({}) = {} does not perturb INDVR({}): it must be > 0"};
inline constexpr MessageSpec kSearchBoundsCrossed{"SEARCH_BOUNDS_CROSSED", S::error,
                                                  "UMIN({}) is above UMAX({}): INDVR({}) has no allowed value"};
inline constexpr MessageSpec kSearchInputNotAtEvent{"SEARCH_INPUT_NOT_AT_EVENT", S::error,
                                                    "INDVR({}) = '{}' is set only in the first $GENDAT, not at event {}"};
inline constexpr MessageSpec kSearchSegmentInequality{
    "SEARCH_SEGMENT_INEQUALITY", S::error,
    "DEPSEG({}) = {} puts an inequality (IDEPVR({}) = {}) in a segment: a subproblem's constraints are equalities"};
inline constexpr MessageSpec kSearchTargetNotInSegment{
    "SEARCH_TARGET_NOT_IN_SEGMENT", S::error,
    "TGTVAR({}) = 1 but DEPVR({}) is a master-problem constraint (DEPSEG({}) = 0): only a segment's target can vary"};
inline constexpr MessageSpec kSearchSegmentNotSquare{
    "SEARCH_SEGMENT_NOT_SQUARE", S::error,
    "segment {} has {} control(s) (INDSEG) for {} constraint(s) (DEPSEG): a subproblem needs as many of each"};
inline constexpr MessageSpec kSearchNoMasterVariable{
    "SEARCH_NO_MASTER_VARIABLE", S::error,
    "every INDVR is a segment's control (INDSEG > 0) and no segment target varies (TGTVAR): the master problem has "
    "no variable"};
inline constexpr MessageSpec kSearchTableItemUnknown{
    "SEARCH_TABLE_ITEM_UNKNOWN", S::error,
    "'{}' names no input of a table a search can vary: after the table's NAME and a dot, F(k), F(i,j,...) or MULT"};
inline constexpr MessageSpec kSearchTableUndefined{"SEARCH_TABLE_UNDEFINED", S::error,
                                                   "INDVR({}) = '{}': no $TABLE is named '{}'"};
inline constexpr MessageSpec kSearchTableValueOutOfRange{
    "SEARCH_TABLE_VALUE_OUT_OF_RANGE", S::error, "INDVR({}) = '{}': table '{}' has no such value (its F is {})"};
inline constexpr MessageSpec kSearchTableMultiplierVariable{
    "SEARCH_TABLE_MULTIPLIER_VARIABLE", S::error,
    "INDVR({}) = '{}': the MULT of table '{}' is the variable {}, which a search cannot vary"};
inline constexpr MessageSpec kSearchTableEventUnused{
    "SEARCH_TABLE_EVENT_UNUSED", S::warning,
    "INDPH({}) = {} is not used: INDVR({}) = '{}' is a value of a table, the same at every event"};
// ---- command-line overrides (--set)
inline constexpr MessageSpec kOverrideInvalid{"OVERRIDE_INVALID", S::error, "--set cannot change the deck: {}"};
// ---- Monte Carlo ($MONTE)
inline constexpr MessageSpec kMonteNoDispersion{"MONTE_NO_DISPERSION", S::error, "the $MONTE disperses no input (DISVR)"};
inline constexpr MessageSpec kMonteNoOutput{"MONTE_NO_OUTPUT", S::error, "the $MONTE records no variable (MCVR)"};
inline constexpr MessageSpec kMonteNoSuchEvent{"MONTE_NO_SUCH_EVENT", S::error, "{} = {}: no event has that number"};
inline constexpr MessageSpec kMonteIncomplete{"MONTE_INCOMPLETE", S::error, "DISTYP({}) = '{}' needs {}({})"};
inline constexpr MessageSpec kMonteBoundsCrossed{"MONTE_BOUNDS_CROSSED", S::error,
                                                 "DISMIN({}) is not below DISMAX({}): DISVR({}) has no range"};
inline constexpr MessageSpec kMonteValueOutOfRange{"MONTE_VALUE_OUT_OF_RANGE", S::error,
                                                   "{}({}) = {} is outside the range of {}, the input DISVR({}) disperses"};
inline constexpr MessageSpec kMonteNoNominal{"MONTE_NO_NOMINAL", S::error,
                                             "DISVR({}) = '{}' has no value at event {} to disperse about"};
inline constexpr MessageSpec kMonteInputNotAtEvent{"MONTE_INPUT_NOT_AT_EVENT", S::error,
                                                   "DISVR({}) = '{}' is set only in the first $GENDAT, not at event {}"};
inline constexpr MessageSpec kMonteDispersedTwice{"MONTE_DISPERSED_TWICE", S::error,
                                                  "DISVR({}) and DISVR({}) both disperse '{}' of event {}"};
inline constexpr MessageSpec kMonteCorrelation{"MONTE_CORRELATION", S::error, "DISCOR is not a correlation matrix: {}"};
inline constexpr MessageSpec kMonteRetargetNoSearch{"MONTE_RETARGET_NO_SEARCH", S::error,
                                                    "RETARG = .TRUE. re-runs the $SEARCH, but the deck has none"};
inline constexpr MessageSpec kMonteTooManySamples{"MONTE_TOO_MANY_SAMPLES", S::error,
                                                  "NSAMP and the grids make {} samples, more than {}"};

inline constexpr auto kAll = std::to_array<MessageSpec>({
    kDeckUnreadable, kDeckTooLarge, kDeckTooManyGroups, kDeckPathNotUtf8, kDeckEmpty, kUnknownGroup, kMonteRepeated,
    kSearchRepeated, kUnknownInput,
    kInputInOtherGroup, kNotAnArray, kSubscriptCount, kSubscriptOutOfRange, kTooManyValues, kWrongType,
    kNotAnInteger, kUnknownChoice, kUnknownVariable, kPeakOfPeak, kPeakEventUnknown, kTooManyDeckVariables,
    kVardefNameMissing, kVardefExprMissing, kVardefNameInvalid, kVardefSyntax, kVardefUnknownOperand, kVardefCycle,
    kVardefUnit, kUnknownInputName, kOutOfRange, kDuplicateAssignment,
    kFirstEventOnly, kEventMissing, kEventNotIncreasing, kCriterionMissing, kValueMissing, kFirstEventCriterion,
    kTimeNeverReached,
    kRepeatIncomplete, kRepeatOnlyForRepeating, kFesnMissing, kFesnNoSuchEvent, kFesnFirstEvent, kPositionMissing,
    kPositionConflict, kPositionIncomplete, kVelocityMissing, kVelocityConflict, kVelocityIncomplete,
    kRangeEventMissing, kEpochMalformed, kEpochWithSunAngles, kTargetConflict, kTargetIncomplete,
    kModelInputMissing, kWindFormConflict, kWindIncomplete, kTableArgument, kSphereMadeOblate,
    kTableUndefined, kTableDuplicate, kTableUnused, kTableRequired, kTableDimensionConflict, kAeroTablesMissing,
    kAeroReferenceAreaMissing, kTableElementsMissing, kJettisonTwice, kJettisonEventMissing, kJettisonEventInvalid,
    kImpulseGivenTwice, kImpulseIspMissing,
    kSearchNoVariables, kSearchIncomplete, kSearchNoSuchEvent, kSearchNoObjective, kSearchNoStartValue,
    kSearchInputNotAtEvent, kSearchBoundsCrossed, kSearchSegmentInequality, kSearchTargetNotInSegment,
    kSearchSegmentNotSquare, kSearchNoMasterVariable, kSearchValueOutOfRange, kSearchPerturbationNotPositive,
    kSearchTableItemUnknown, kSearchTableUndefined, kSearchTableValueOutOfRange, kSearchTableMultiplierVariable,
    kSearchTableEventUnused,
    kMonteNoDispersion, kMonteNoOutput, kMonteNoSuchEvent, kMonteIncomplete, kMonteBoundsCrossed,
    kMonteValueOutOfRange, kMonteNoNominal, kMonteInputNotAtEvent, kMonteDispersedTwice, kMonteCorrelation,
    kMonteRetargetNoSearch, kMonteTooManySamples, kOverrideInvalid,
});

}  // namespace openpost::input::messages
