// candela, a CPU renderer, as a library: #include <candela/candela.h> and link candela::candela
// (CMake: find_package(candela) ; pkg-config: candela). docs/api.md describes the API.
//   candela::Scene scene = candela::Scene::load("model.glb");
//   candela::RenderOptions options;
//   options.width = 640, options.height = 480;
//   options.aovs = {candela::Aov::Depth, candela::Aov::ObjectId};
//   candela::Frame frame = candela::render(scene, options);
//   candela::write_color(frame, "out.png");
#pragma once
#include <candela/camera.h>
#include <candela/debug.h>
#include <candela/drawing.h>
#include <candela/error.h>
#include <candela/frame.h>
#include <candela/image_io.h>
#include <candela/light.h>
#include <candela/material.h>
#include <candela/mesh.h>
#include <candela/progress.h>
#include <candela/render.h>
#include <candela/scene.h>
#include <candela/texture.h>
#include <candela/types.h>
#include <candela/version.h>
