openpost_add_unit_tests(integrators
  # the methods' coefficients
  tableau_test.cpp
  # one step: reference values, failures, reuse of the end-point derivative, no allocation
  stepper_test.cpp
  allocation_test.cpp
  # order of accuracy, reversibility, two-body invariants (STYLE.md P6)
  order_test.cpp
  conservation_test.cpp
  # dense output and the step guard
  dense_output_test.cpp
  step_guard_test.cpp
)
target_compile_definitions(openpost_integrators_tests PRIVATE
  OPENPOST_REFERENCE_DIR="${OPENPOST_REFERENCE_DIR}"
  OPENPOST_REQUIRE_REFDATA=$<BOOL:${OPENPOST_REQUIRE_REFDATA}>)
