# config: the readers of user files (sea states, hulls, scenarios: JSON), above the physics
# modules, which take plain structs (buoyancy::Hull, engine::Scenario, ocean::SeaStateSpec).
seaway_module(config DEPS seaway::config_hydrodb seaway::sim seaway::engine seaway::buoyancy seaway::ocean nlohmann_json::nlohmann_json)
# config/hydrodb: hydrodynamic database files (WAMIT, Capytaine NetCDF, BEMIO HDF5)
add_subdirectory(hydrodb)
