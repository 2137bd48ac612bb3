openpost_add_domain(atmosphere
  SOURCES
    # the interface's altitude range (ATMOUT)
    atmosphere.cpp
    # layered hydrostatics shared by the standard and Patrick AFB atmospheres
    hydrostatics.cpp
    thermosphere_1962.cpp
    # the models (manual Section IV, "Atmosphere Models")
    us1962.cpp
    us1976.cpp
    us1976_thermosphere.cpp
    us1976_thermosphere_data.cpp
    patrick1963.cpp
    patrick1963_data.cpp
    simple_models.cpp
    factory.cpp
    # winds (Eq. IV-16 to IV-19)
    wind.cpp
  DEPENDS core math)
