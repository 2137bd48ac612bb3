openpost_add_unit_tests(atmosphere
  reference_data.cpp
  hydrostatics_test.cpp
  us1976_test.cpp
  us1962_test.cpp
  patrick1963_test.cpp
  simple_models_test.cpp
  factory_test.cpp
  altitude_range_test.cpp
  wind_test.cpp
)
target_compile_definitions(openpost_atmosphere_tests PRIVATE
  OPENPOST_REFERENCE_DIR="${OPENPOST_REFERENCE_DIR}"
  OPENPOST_REQUIRE_REFDATA=$<BOOL:${OPENPOST_REQUIRE_REFDATA}>)
