# buoyancy: hull meshes, hydrostatics, waterline clipping, panel forces, RAO models. No Bullet.
seaway_module(buoyancy DEPS seaway::ocean Eigen3::Eigen)
# bundled assets (assets/hulls): found at run time through $SEAWAY_ASSETS or this source tree
target_compile_definitions(seaway_buoyancy PRIVATE SEAWAY_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets")
