# sim: the scenario harness above the stepping core — scenario data, the one scenario → World
# builder, runner, recorder, metrics, manoeuvres, the towing tank, restraint, helm, statistics.
seaway_module(sim DEPS seaway::engine seaway::hydro seaway::buoyancy seaway::ocean
              PRIVATE_DEPS nlohmann_json::nlohmann_json)
