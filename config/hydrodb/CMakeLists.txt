# config_hydrodb: readers and writers of hydrodynamic databases (WAMIT .1/.3/.hst, Capytaine
# NetCDF, WEC-Sim BEMIO HDF5), the Hulme hemisphere generator and the hull-file loader.
# Above hydro and buoyancy; buoyancy never links it.
find_package(PkgConfig REQUIRED)
pkg_check_modules(NETCDF REQUIRED IMPORTED_TARGET netcdf)
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5)
file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(seaway_config_hydrodb STATIC ${srcs})
target_include_directories(seaway_config_hydrodb PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(seaway_config_hydrodb PUBLIC seaway::hydro seaway::buoyancy seaway::core
                      PkgConfig::NETCDF PkgConfig::HDF5)
add_library(seaway::config_hydrodb ALIAS seaway_config_hydrodb)
