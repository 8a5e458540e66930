// The fuzz targets, one CANDELA_FUZZ_TARGET(name) each for tests/fuzz/fuzz_<name>.cpp (read by
// replay_main.cpp; CMakeLists.txt keeps the same list).
CANDELA_FUZZ_TARGET(scene_json)
CANDELA_FUZZ_TARGET(obj)
CANDELA_FUZZ_TARGET(gltf)
CANDELA_FUZZ_TARGET(glb)
CANDELA_FUZZ_TARGET(svg)
CANDELA_FUZZ_TARGET(views)
CANDELA_FUZZ_TARGET(radiosity)
CANDELA_FUZZ_TARGET(hdr)
CANDELA_FUZZ_TARGET(exr)
CANDELA_FUZZ_TARGET(texture)
