#!/usr/bin/env python3
# Writes tests/decks/bad/validation/*.deck: each a small valid deck with one mistake, the
# mistake's place marked @@ in the text below; the marker is removed and its line:column written
# on the deck's '! expect:' line. Run it after editing a case; commit the decks it writes.
import os, re
OUT=os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', 'tests', 'decks', 'bad', 'validation')
BASE_FIRST = """$GENDAT
  GDLAT = 28.5, LONG = -80.6, ALTITO = 1000.0,
  VELR = 100.0, GAMMAR = 10.0, AZVELR = 90.0,
  WGTSG = 10000.0, SREF = 1.0, FESN = 2,
{extra}$END
"""
SECOND = "$GENDAT  EVENT = 2, CRITR = 'TIME', VALUE = 10.0  $END\n"
SEARCH = "$SEARCH  INDVR = 'WGTSG', INDPH = 1, DEPVR = 'ALTITO', DEPPH = 2, DEPVAL = 2000.0 {extra}$END\n"
def first(extra=""):
    return BASE_FIRST.format(extra=("  "+extra+"\n") if extra else "")
cases = {
 'unknown_input': ("a misspelt input, with the nearest name suggested", first("@@ALTIT = 1000.0,").replace("ALTITO = 1000.0,","ALTITO = 1000.0,") + SECOND),
 'input_in_other_group': ("a $SEARCH input written in $GENDAT", first("@@SRCHM = 'PGA',") + SECOND),
 'not_an_array': ("a subscript on a single-valued input", first().replace("ALTITO = 1000.0","@@ALTITO(2) = 1000.0") + SECOND),
 'subscript_count': ("two subscripts on a one-dimensional input", first("@@CDT(1,2) = 'CD',") + SECOND + "$TABLE NAME = 'CD', ARGS = 'MACH', X = 0.0, 1.0, F = 0.1, 0.1 $END\n"),
 'subscript_out_of_range': ("a subscript past the end of an array", first("@@CDT(9) = 'CD',") + SECOND + "$TABLE NAME = 'CD', ARGS = 'MACH', X = 0.0, 1.0, F = 0.1, 0.1 $END\n"),
 'too_many_values': ("more values than an array holds", first("@@CDT = 9*'CD',") + SECOND + "$TABLE NAME = 'CD', ARGS = 'MACH', X = 0.0, 1.0, F = 0.1, 0.1 $END\n"),
 'wrong_type_number_for_choice': ("a number where a choice is wanted", first("PLANET = @@4.0,") + SECOND),
 'wrong_type_string_for_real': ("a string where a number is wanted", first().replace("ALTITO = 1000.0","ALTITO = @@'1000'") + SECOND),
 'wrong_type_number_for_variable': ("a number in a print list", first("PRNT = 'TIME', @@3,") + SECOND),
 'not_an_integer': ("a real where a whole number is wanted", first() + SECOND + SEARCH.format(extra="MAXITR = @@2.5 ")),
 'unknown_choice': ("a misspelt model name", first("PLANET = @@'WGS48',") + SECOND),
 'unknown_choice_integrator': ("an integrator that does not exist", first("INTEG = @@'RK5',") + SECOND),
 'unknown_variable': ("a misspelt variable in the print list", first("PRNT = 'TIME', @@'ALTTO',") + SECOND),
 'unknown_criterion_variable': ("an event criterion that is not a variable", first() + "$GENDAT  EVENT = 2, CRITR = @@'TIM', VALUE = 10.0  $END\n"),
 'unknown_input_name': ("a search variable that is not an input", first() + SECOND + SEARCH.replace("INDVR = 'WGTSG'","INDVR = @@'WGTSGX'").format(extra="")),
 'out_of_range_latitude': ("a latitude beyond the pole", first().replace("GDLAT = 28.5","GDLAT = @@95.0") + SECOND),
 'out_of_range_weight': ("a negative weight", first().replace("WGTSG = 10000.0","WGTSG = @@-10.0") + SECOND),
 'out_of_range_step': ("a zero integration step", first("DT = @@0.0,") + SECOND),
 'first_event_only': ("an initial condition set at a later event", first() + "$GENDAT  EVENT = 2, CRITR = 'TIME', VALUE = 10.0, @@ALTITO = 5.0  $END\n"),
 'units_at_later_event': ("UNITS set at a later event", first() + "$GENDAT  EVENT = 2, CRITR = 'TIME', VALUE = 10.0, @@UNITS = 'ENGLISH'  $END\n"),
 'event_missing': ("a later $GENDAT without EVENT", first().replace("FESN = 2","FESN = 1") + "@@$GENDAT  CRITR = 'TIME', VALUE = 10.0  $END\n"),
 'event_not_increasing': ("event numbers that go down", first() + SECOND + "$GENDAT  @@EVENT = 1.5, CRITR = 'TIME', VALUE = 20.0  $END\n"),
 'event_repeated': ("the same event number twice", first() + SECOND + "$GENDAT  @@EVENT = 2, CRITR = 'TIME', VALUE = 20.0  $END\n"),
 'criterion_missing': ("an event without a criterion", first() + "@@$GENDAT  EVENT = 2, VALUE = 10.0  $END\n"),
 'value_missing': ("a criterion without a value", first() + "$GENDAT  EVENT = 2, @@CRITR = 'TIME'  $END\n"),
 'first_event_criterion': ("a criterion on the first event", first("@@CRITR = 'TIME',") + SECOND),
 'repeat_incomplete': ("a repeating event without its count", first() + "$GENDAT  EVENT = 2, @@EVTYPE = 'REPEATING', CRITR = 'TIME', VALUE = 1.0, REPINC = 1.0  $END\n"),
 'repeat_not_repeating': ("a repeat count on a primary event", first() + "$GENDAT  EVENT = 2, CRITR = 'TIME', VALUE = 10.0, @@REPNUM = 3  $END\n"),
 'fesn_missing': ("no final event number", "@@"+first().replace("SREF = 1.0, FESN = 2,","SREF = 1.0,") + SECOND),
 'fesn_no_such_event': ("a final event number that no event has", first().replace("FESN = 2","@@FESN = 3") + SECOND),
 'position_missing': ("no initial position", "@@"+first().replace("GDLAT = 28.5, LONG = -80.6, ALTITO = 1000.0,","") + SECOND),
 'position_conflict': ("two initial positions", first("@@XI = 6.4E6, YI = 0.0, ZI = 0.0,") + SECOND),
 'position_conflict_latitudes': ("geodetic and geocentric latitude both given", first("@@GCLAT = 28.3,") + SECOND),
 'position_incomplete': ("a position without altitude", "@@"+first().replace(" ALTITO = 1000.0,","") + SECOND),
 'position_incomplete_inertial': ("inertial position without ZI", "@@"+first().replace("GDLAT = 28.5, LONG = -80.6, ALTITO = 1000.0,","XI = 6.4E6, YI = 0.0,") + SECOND),
 'velocity_missing': ("no initial velocity", "@@"+first().replace("VELR = 100.0, GAMMAR = 10.0, AZVELR = 90.0,","") + SECOND),
 'velocity_conflict': ("two initial velocities", first("@@VELI = 400.0,") + SECOND),
 'velocity_conflict_with_orbit': ("orbital parameters beside a velocity", first().replace("GDLAT = 28.5, LONG = -80.6, ALTITO = 1000.0,","ALTP = 200000.0, ALTA = 300000.0, INC = 28.5,").replace("VELR = 100.0","@@VELR = 100.0") + SECOND),
 'velocity_incomplete': ("inertial velocity without VZI", "@@"+first().replace("VELR = 100.0, GAMMAR = 10.0, AZVELR = 90.0,","VXI = 1.0, VYI = 2.0,") + SECOND),
 'table_undefined': ("an aerodynamic table that is not defined", first("AERO = 'LIFTDRAG', @@CDT = 'CDX',") + SECOND),
 'table_duplicate': ("two tables of one name", first("AERO = 'LIFTDRAG', CDT = 'CD',") + SECOND + "$TABLE NAME = 'CD', ARGS = 'MACH', X = 0.0, 1.0, F = 0.1, 0.1 $END\n$TABLE @@NAME = 'CD', ARGS = 'MACH', X = 0.0, 1.0, F = 0.2, 0.2 $END\n"),
 'table_values_missing': ("a table without values", first("AERO = 'LIFTDRAG', CDT = 'CD',") + SECOND + "@@$TABLE NAME = 'CD', ARGS = 'MACH', X = 0.0, 1.0 $END\n"),
 'table_breakpoints_not_increasing': ("breakpoints out of order", first("AERO = 'LIFTDRAG', CDT = 'CD',") + SECOND + "@@$TABLE NAME = 'CD', ARGS = 'MACH', X = 0.0, 2.0, 1.0, F = 0.1, 0.1, 0.1 $END\n"),
 'table_value_count': ("a table with too few values", first("AERO = 'LIFTDRAG', CDT = 'CD',") + SECOND + "@@$TABLE NAME = 'CD', ARGS = 'MACH', X = 0.0, 1.0, 2.0, F = 0.1, 0.1 $END\n"),
 'table_unknown_argument': ("a table argument that is not a variable", first("AERO = 'LIFTDRAG', CDT = 'CD',") + SECOND + "$TABLE NAME = 'CD', ARGS = @@'MACHNO', X = 0.0, 1.0, F = 0.1, 0.1 $END\n"),
 'aero_tables_missing': ("lift/drag aerodynamics without a drag table", first("@@AERO = 'LIFTDRAG',") + SECOND),
 'aero_reference_area_missing': ("aerodynamics without a reference area", first("AERO = 'LIFTDRAG', CDT = 'CD',").replace("SREF = 1.0,", "@@SREF = 0.0,") + SECOND + "$TABLE NAME = 'CD', ARGS = 'MACH', X = 0.0, 1.0, F = 0.1, 0.1 $END\n"),
 'search_repeated': ("two $SEARCH groups", first() + SECOND + SEARCH.format(extra="") + "@@" + SEARCH.format(extra="")),
 'search_no_independent': ("a search without independent variables", first() + SECOND + "@@$SEARCH  DEPVR = 'ALTITO', DEPPH = 2, DEPVAL = 2000.0  $END\n"),
 'search_incomplete': ("an independent variable without its event", first() + SECOND + "$SEARCH  @@INDVR = 'WGTSG', DEPVR = 'ALTITO', DEPPH = 2, DEPVAL = 2000.0  $END\n"),
 'search_no_such_event': ("a constraint at an event that does not exist", first() + SECOND + "$SEARCH  INDVR = 'WGTSG', INDPH = 1, DEPVR = 'ALTITO', @@DEPPH = 7, DEPVAL = 2000.0  $END\n"),
 'search_objective_incomplete': ("a cost without its event", first() + SECOND + SEARCH.format(extra="@@OPT = 'MAX', OPTVAR = 'VELI' ")),
 'search_no_start_value': ("an independent variable with no value to start from", first() + SECOND + "$SEARCH  @@INDVR = 'ALTMAX', INDPH = 1, DEPVR = 'ALTITO', DEPPH = 2, DEPVAL = 2000.0  $END\n"),
 'search_input_not_at_event': ("an initial condition varied at a later event", first() + SECOND + "$SEARCH  INDVR = 'ALTITO', @@INDPH = 2, DEPVR = 'ALTITO', DEPPH = 2, DEPVAL = 2000.0  $END\n"),
 'unknown_group': ("a misspelt group name", first() + SECOND + "@@$GENDATA  EVENT = 3  $END\n"),
 'monte_not_available': ("a Monte Carlo group", first() + SECOND + "@@$MONTE  $END\n"),
 'atmosphere_table_missing': ("a tabulated atmosphere without its tables", first("@@ATMOS = 'TABLE',") + SECOND),
 'atmosphere_table_argument': ("an atmosphere table of the wrong argument", first("ATMOS = 'TABLE', @@PREST = 'P', TEMPT = 'T',") + SECOND + "$TABLE NAME = 'P', ARGS = 'MACH', X = 0.0, 1.0, F = 1.0, 1.0 $END\n$TABLE NAME = 'T', ARGS = 'ALTITO', X = 0.0, 1.0, F = 1.0, 1.0 $END\n"),
 'wind_form_conflict': ("a wind given both as components and as speed and azimuth", first("WINDN = 'W', @@WINDS = 'W', WINDAZ = 'A',") + SECOND + "$TABLE NAME = 'W', ARGS = 'ALTITO', X = 0.0, 1.0, F = 1.0, 1.0 $END\n$TABLE NAME = 'A', ARGS = 'ALTITO', X = 0.0, 1.0, F = 1.0, 1.0 $END\n"),
 'wind_incomplete': ("a wind speed without its azimuth", first("@@WINDS = 'W',") + SECOND + "$TABLE NAME = 'W', ARGS = 'ALTITO', X = 0.0, 1.0, F = 1.0, 1.0 $END\n"),
 'wind_argument_mismatch': ("wind tables of different arguments", "@@" + first("WINDN = 'W', WINDE = 'E',") + SECOND + "$TABLE NAME = 'W', ARGS = 'ALTITO', X = 0.0, 1.0, F = 1.0, 1.0 $END\n$TABLE NAME = 'E', ARGS = 'TIME', X = 0.0, 1.0, F = 1.0, 1.0 $END\n"),
 'planet_prolate': ("a polar radius above the equatorial one", first("@@PLANET = 'WGS84', RP = 7.0E6,") + SECOND),
 'no_gendat': ("a deck with no $GENDAT", "@@$TABLE NAME = 'CD', ARGS = 'MACH', X = 0.0, 1.0, F = 0.1, 0.1 $END\n"),
}
ids = {
 'unknown_input':'UNKNOWN_INPUT','input_in_other_group':'INPUT_IN_OTHER_GROUP','not_an_array':'NOT_AN_ARRAY',
 'subscript_count':'SUBSCRIPT_COUNT','subscript_out_of_range':'SUBSCRIPT_OUT_OF_RANGE','too_many_values':'TOO_MANY_VALUES',
 'wrong_type_number_for_choice':'WRONG_TYPE','wrong_type_string_for_real':'WRONG_TYPE','wrong_type_number_for_variable':'WRONG_TYPE',
 'not_an_integer':'NOT_AN_INTEGER','unknown_choice':'UNKNOWN_CHOICE','unknown_choice_integrator':'UNKNOWN_CHOICE',
 'unknown_variable':'UNKNOWN_VARIABLE','unknown_criterion_variable':'UNKNOWN_VARIABLE','unknown_input_name':'UNKNOWN_INPUT_NAME',
 'out_of_range_latitude':'OUT_OF_RANGE','out_of_range_weight':'OUT_OF_RANGE','out_of_range_step':'OUT_OF_RANGE',
 'first_event_only':'FIRST_EVENT_ONLY','units_at_later_event':'FIRST_EVENT_ONLY','event_missing':'EVENT_MISSING',
 'event_not_increasing':'EVENT_NOT_INCREASING','event_repeated':'EVENT_NOT_INCREASING','criterion_missing':'CRITERION_MISSING',
 'value_missing':'VALUE_MISSING','first_event_criterion':'FIRST_EVENT_CRITERION','repeat_incomplete':'REPEAT_INCOMPLETE',
 'repeat_not_repeating':'REPEAT_NOT_REPEATING','fesn_missing':'FESN_MISSING','fesn_no_such_event':'FESN_NO_SUCH_EVENT',
 'position_missing':'POSITION_MISSING','position_conflict':'POSITION_CONFLICT','position_conflict_latitudes':'POSITION_CONFLICT',
 'position_incomplete':'POSITION_INCOMPLETE','position_incomplete_inertial':'POSITION_INCOMPLETE','velocity_missing':'VELOCITY_MISSING',
 'velocity_conflict':'VELOCITY_CONFLICT','velocity_conflict_with_orbit':'VELOCITY_CONFLICT','velocity_incomplete':'VELOCITY_INCOMPLETE',
 'table_undefined':'TABLE_UNDEFINED','table_duplicate':'TABLE_DUPLICATE','table_values_missing':'TABLE_INPUT_MISSING',
 'table_breakpoints_not_increasing':'TABLE_BREAKPOINTS_NOT_INCREASING','table_value_count':'TABLE_VALUE_COUNT_MISMATCH',
 'table_unknown_argument':'UNKNOWN_VARIABLE','aero_tables_missing':'AERO_TABLES_MISSING','aero_reference_area_missing':'AERO_REFERENCE_AREA_MISSING','search_repeated':'SEARCH_REPEATED',
 'search_no_independent':'SEARCH_NO_INDEPENDENT','search_incomplete':'SEARCH_INCOMPLETE','search_no_such_event':'SEARCH_NO_SUCH_EVENT',
 'search_objective_incomplete':'SEARCH_OBJECTIVE_INCOMPLETE','search_no_start_value':'SEARCH_NO_START_VALUE',
 'search_input_not_at_event':'SEARCH_INPUT_NOT_AT_EVENT','unknown_group':'UNKNOWN_GROUP','monte_not_available':'MONTE_NOT_AVAILABLE',
 'no_gendat':'DECK_NO_GENDAT', 'atmosphere_table_missing':'MODEL_INPUT_MISSING', 'atmosphere_table_argument':'TABLE_ARGUMENT',
 'wind_form_conflict':'WIND_FORM_CONFLICT', 'wind_incomplete':'WIND_INCOMPLETE', 'wind_argument_mismatch':'WIND_ARGUMENT_MISMATCH',
 'planet_prolate':'PLANET_POLAR_RADIUS_EXCEEDS_EQUATORIAL',
}
for name,(what,text) in cases.items():
    body = "! " + what + "\n" + text
    lines = body.split("\n")
    # expect line is line 1; body starts at line 2
    for i,l in enumerate(lines):
        if "@@" in l:
            line = i + 2; col = l.index("@@") + 1
            lines[i] = l.replace("@@","",1)
            break
    else:
        raise SystemExit("no marker in "+name)
    if name == 'no_gendat': line, col = 1, 1  # a deck-level error is reported at the top of the file
    content = f"! expect: {ids[name]} at {line}:{col}\n" + "\n".join(lines)
    open(os.path.join(OUT, name + ".deck"),"w").write(content)
print(len(cases))
