openpost_add_domain(planet
  SOURCES
    # constants and presets (manual Section IV)
    planet_constants.cpp
    presets.cpp
    # oblate geometry (Eq. IV-1, VI-4, VI-5, VII-7)
    spheroid.cpp
    geodetic.cpp
    planet_position.cpp
    # gravity (Eqs. IV-2 to IV-4)
    gravity_settings.cpp
    zonal_gravity.cpp
    gravity_field.cpp
  DEPENDS core math)
