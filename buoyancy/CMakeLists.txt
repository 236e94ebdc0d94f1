# buoyancy: hull meshes, hydrostatics, waterline clipping, panel forces, RAO models. No Bullet.
seaway_module(buoyancy DEPS seaway::ocean Eigen3::Eigen)
# bundled assets (assets/hulls): found at run time through $SEAWAY_ASSETS or this source tree
target_compile_definitions(seaway_buoyancy PRIVATE SEAWAY_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets")
# the deep-water kinematics kernel: an AVX2+FMA build chosen at run time (cpu check) and a
# baseline build; both need -fno-trapping-math for GCC to vectorise their clamps
set_source_files_properties(wave_kinematics_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma;-fno-trapping-math")
set_source_files_properties(wave_kinematics.cpp PROPERTIES COMPILE_OPTIONS "-fno-trapping-math")
