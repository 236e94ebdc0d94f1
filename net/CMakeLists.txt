# net: DIS entity state (IEEE 1278.1) and NMEA 0183 out, remote entities in. Reads engine's state
# view only; geodesy through GeographicLib (Debian libgeographiclib-dev).
find_package(GeographicLib QUIET)
if(GeographicLib_FOUND AND GeographicLib_LIBRARIES)
  set(geographiclib_libs ${GeographicLib_LIBRARIES})
else()
  pkg_check_modules(GEOGRAPHICLIB REQUIRED IMPORTED_TARGET geographiclib)
  set(geographiclib_libs PkgConfig::GEOGRAPHICLIB)
endif()
seaway_module(net DEPS seaway::ocean seaway::core PRIVATE_DEPS ${geographiclib_libs})
