"""The Python module as a user meets it (docs/python.md): scenes from arrays and files, frames as
numpy arrays without copies, AOV values against analytic references, OpenCV cameras against
K [R | t] computed here in numpy, errors, progress, the GIL, and thread-count determinism."""
import os
import threading
import time

import numpy as np
import pytest

import candela

# The square [-1, 1]^2 in z = 0 facing +z: triangle 0 is x > y, triangle 1 x < y.
SQUARE_V = np.array([[-1, -1, 0], [1, -1, 0], [1, 1, 0], [-1, 1, 0]], dtype=np.float32)
SQUARE_F = np.array([[0, 1, 2], [0, 2, 3]], dtype=np.int64)  # trimesh's dtype
SQUARE_N = np.tile(np.float32([0, 0, 1]), (4, 1))
SQUARE_UV = np.array([[0, 0], [1, 0], [1, 1], [0, 1]], dtype=np.float32)


def square_scene(size=2.0, z=0.0, width=64, height=48):
    s = candela.Scene()
    red = candela.Material(name="red", base_color=(0.8, 0.2, 0.1))
    t = np.diag([size, size, 1.0, 1.0])
    t[2, 3] = z
    s.add_mesh(SQUARE_V, SQUARE_F, normals=SQUARE_N, uvs=SQUARE_UV, material=red, transform=t,
               name="square")
    s.add_light(candela.DirectionalLight(direction=(0, 0, -1)))
    s.camera = candela.look_at((0, 0, 5), (0, 0, 0))
    s.set_image_size(width, height)
    return s


def boxes_scene():
    s = candela.Scene()
    floor = s.add_material(base_color=(0.6, 0.6, 0.6))
    blue = s.add_material(base_color=(0.1, 0.3, 0.9))
    rx = np.eye(4)
    rx[1:3, 1:3] = [[0, 1], [-1, 0]]  # -90 degrees about x: +z to +y
    s.add_mesh(SQUARE_V, SQUARE_F, material=floor, transform=rx @ np.diag([4, 4, 1, 1]))
    near = np.diag([0.6, 0.6, 1, 1])
    near[:3, 3] = [-0.8, 0.6, 0.3]
    s.add_mesh(SQUARE_V, SQUARE_F, material=blue, transform=near, name="near")
    s.add_light(candela.PointLight(position=(2, 4, 3)))
    s.camera = candela.look_at((0.3, 1.6, 4), (0, 0.4, 0), fov_y=50)
    s.set_image_size(80, 60)
    return s


def test_a_built_scene_renders_exactly_as_the_same_scene_from_json(tmp_path):
    (tmp_path / "square.obj").write_text(
        "v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\n"
        "f 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n")
    (tmp_path / "square.json").write_text("""{
      "image": {"width": 64, "height": 48},
      "camera": {"eye": [0, 0, 5], "target": [0, 0, 0]},
      "lights": [{"type": "directional", "direction": [0, 0, -1]}],
      "materials": {"red": {"color": [0.8, 0.2, 0.1]}},
      "nodes": [{"mesh": "square.obj", "material": "red", "transform": {"scale": [2, 2, 1]}}]}""")
    built, loaded = square_scene(), candela.load(tmp_path / "square.json")
    for renderer in ("raster", "whitted"):
        a = built.render(renderer, aov=["depth", "normal", "uv", "mask"])
        b = loaded.render(renderer, aov=["depth", "normal", "uv", "mask"])
        for key in ("color", "depth", "normal", "uv", "mask"):
            assert np.array_equal(a[key], b[key]), (renderer, key)
        assert np.array_equal(a.to_srgb8(), b.to_srgb8())


def test_aovs_have_their_shapes_dtypes_and_background_values():
    s = square_scene()
    extra = {"raster": {}, "whitted": {"spp": 1}, "path": {"spp": 1},
             "photon": {"spp": 1, "photons": 1000, "caustic_photons": 1000},
             "radiosity": {"patch_area": 0.5}}
    for renderer in candela.RENDERERS:
        f = s.render(renderer, aov="all", **extra[renderer])
        assert f["color"].shape == (48, 64, 3) and f["color"].dtype == np.float32
        for name in ("depth", "distance", "mask"):
            assert f[name].shape == (48, 64) and f[name].dtype == np.float32, name
        for name in ("normal", "normal_view", "albedo"):
            assert f[name].shape == (48, 64, 3) and f[name].dtype == np.float32, name
        assert f["uv"].shape == (48, 64, 2)
        for name in ("object_id", "triangle_id", "material_id", "overdraw"):
            assert f[name].shape == (48, 64) and f[name].dtype == np.uint32, name
        assert f["object_id"][24, 32] == 1 and f["material_id"][24, 32] == 2, renderer
        assert np.isinf(f["depth"][0, 0]) and np.isinf(f["distance"][0, 0]), renderer
        assert f["object_id"][0, 0] == 0 and f["mask"][0, 0] == 0, renderer


def test_depth_of_a_plane_is_its_distance_along_the_view_axis():
    s = square_scene(size=10)
    for renderer in ("raster", "whitted"):
        f = s.render(renderer, aov=["depth", "distance"])
        np.testing.assert_allclose(f["depth"], 5.0, atol=2e-5)
        # Distance along each pixel's ray: 5 |K^-1 (u, v, 1)|.
        K, _, _ = candela.opencv_parameters(s.camera, 64, 48)
        v, u = np.mgrid[0:48, 0:64].astype(np.float64)
        rays = np.stack([u, v, np.ones_like(u)], -1) @ np.linalg.inv(K.astype(np.float64)).T
        np.testing.assert_allclose(f["distance"], 5 * np.linalg.norm(rays, axis=-1), atol=2e-5)


def test_triangle_ids_name_the_faces_of_the_mesh():
    f = square_scene(size=10).render(aov=["triangle_id"])
    v, u = np.mgrid[0:48, 0:64]
    x, y = u + 0.5 - 32, 24 - (v + 0.5)
    away = np.abs(x - y) > 1.5
    expected = np.where(x > y, 1, 2)  # faces[0] below the diagonal, faces[1] above; id = index + 1
    assert np.array_equal(f["triangle_id"][away], expected[away])


def test_opencv_cameras_land_points_where_k_r_t_projects_them():
    K = np.array([[70, 12, 47.5 + 25], [0, 72, 35.5 + 15], [0, 0, 1]])  # off-centre, skewed
    eye, target = np.array([0.3, 1.6, 4]), np.array([0, 0.4, 0])
    z = (target - eye) / np.linalg.norm(target - eye)
    x = np.cross(z, [0, 1, 0])
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    R = np.stack([x, y, z])
    t = -R @ eye
    cam = candela.from_opencv(K, R, t, 96, 72)
    s = boxes_scene()
    centre = np.array([-0.8, 0.6, 0.3])
    points = centre + 0.6 * np.array([[0, 0, 0], [0.6, 0.6, 0], [-0.6, 0.5, 0], [0.5, -0.6, 0]])
    cam_points = points @ R.T + t
    uvw = cam_points @ K.T
    uv = uvw[:, :2] / uvw[:, 2:]
    for renderer in ("raster", "whitted"):
        f = s.render(renderer, camera=cam, aov=["object_id", "depth"])
        assert f["object_id"].shape == (72, 96)
        for (u, v), zc in zip(uv, cam_points[:, 2]):
            i, j = int(round(u)), int(round(v))
            assert f["object_id"][j, i] == 2, (renderer, u, v)
            assert abs(f["depth"][j, i] - zc) < 0.05, (renderer, u, v)  # the pixel centre's depth
        assert np.allclose([candela.project(cam, p, 96, 72)[:2] for p in points], uv, atol=1e-3)


def test_frames_are_views_without_copies():
    f = square_scene().render(aov=["depth", "object_id"])
    color, depth = f["color"], f["depth"]
    assert not color.flags.owndata and not depth.flags.owndata
    assert color.base is not None
    del f
    assert color.sum() > 0 and np.isfinite(depth[24, 32])  # the arrays keep the frame alive


def test_to_srgb8_is_the_tone_mapped_colour():
    s = square_scene()
    f = s.render(exposure=1.0, tonemap="reinhard")
    expected = candela.to_srgb8(f["color"], exposure=1.0, tonemap="reinhard")
    assert f.to_srgb8().dtype == np.uint8 and f.to_srgb8().shape == (48, 64, 3)
    assert np.array_equal(f.to_srgb8(), expected)
    assert not np.array_equal(expected, candela.to_srgb8(f["color"]))


def test_errors_raise_candela_error_naming_the_problem(tmp_path):
    with pytest.raises(candela.Error) as e:
        candela.load(tmp_path / "missing.json")
    assert "missing.json" in str(e.value) and e.value.file.endswith("missing.json")
    s = candela.Scene()
    with pytest.raises(candela.Error, match="negative"):
        s.add_mesh(SQUARE_V, -SQUARE_F)
    with pytest.raises(candela.Error, match="uses vertex 7"):
        s.add_mesh(SQUARE_V, [[0, 1, 7]])
    with pytest.raises(candela.Error, match="shape"):
        s.add_mesh(SQUARE_V[:, :2], SQUARE_F)
    with pytest.raises(candela.Error, match="renderer"):
        square_scene().render("rendr")
    with pytest.raises(candela.Error, match="aov"):
        square_scene().render(aov=["colour"])
    with pytest.raises(candela.Error, match="up vector"):
        candela.look_at((0, 0, 5), (0, 0, 0), up=(0, 0, 1))
    with pytest.raises(TypeError):
        square_scene().render(frobnicate=1)
    with pytest.raises(candela.Error, match="opacity"):
        s.add_material(opacity=3)


def test_unused_options_warn():
    with pytest.warns(UserWarning, match="spp"):
        square_scene().render("raster", spp=4)


def test_ignored_scene_features_warn():
    s = square_scene(width=8, height=6)
    s.add_light(candela.PointLight(position=(0, 0, 3), attenuation=(1, 0.1, 0.01)))
    with pytest.warns(UserWarning, match="attenuation of 1 light is ignored"):
        s.render("path", spp=1)


def test_the_same_picture_for_any_thread_count():
    s = boxes_scene()
    for renderer in ("raster", "whitted", "path"):
        spp = 0 if renderer == "raster" else 2
        one = s.render(renderer, threads=1, spp=spp, aov=["depth", "object_id"])
        three = s.render(renderer, threads=3, spp=spp, aov=["depth", "object_id"])
        for key in ("color", "depth", "object_id"):
            assert np.array_equal(one[key], three[key]), (renderer, key)


def test_progress_reaches_one_and_false_cancels():
    s = boxes_scene()
    seen = []
    s.render("whitted", width=320, height=240, progress=lambda f, stage: seen.append((stage, f)))
    assert seen and seen[-1] == ("whitted", 1.0)
    with pytest.raises(candela.Cancelled):
        s.render("whitted", width=320, height=240, progress=lambda f, stage: False)

    def boom(f, stage):
        raise ValueError("stop here")
    with pytest.raises(ValueError, match="stop here"):
        s.render("whitted", width=320, height=240, progress=boom)


def test_rendering_releases_the_gil():
    s = boxes_scene()
    done = threading.Event()
    thread = threading.Thread(
        target=lambda: (s.render("whitted", width=640, height=480, spp=4, threads=1), done.set()))
    ticks = 0
    thread.start()
    while not done.is_set():
        ticks += 1
        time.sleep(0)
    thread.join()
    assert ticks > 100  # this thread ran while the other one rendered


def test_textures_from_arrays_are_top_row_first():
    s = square_scene(size=1.6)
    pixels = np.array([[[255, 0, 0], [0, 255, 0]], [[0, 0, 255], [255, 255, 255]]], np.uint8)
    tex = s.add_texture(pixels, name="quad")
    slot = candela.TextureSlot(texture=tex, filter="nearest")
    s.set_material(2, candela.Material(base_color=(1, 1, 1), shading="unlit",
                                       base_color_texture=slot))
    albedo = s.render(aov=["albedo"])["albedo"]
    assert np.array_equal(albedo[12, 22], [1, 0, 0])
    assert np.array_equal(albedo[12, 42], [0, 1, 0])
    assert np.array_equal(albedo[36, 22], [0, 0, 1])
    assert np.array_equal(albedo[36, 42], [1, 1, 1])


@pytest.mark.skipif(not os.path.isdir(os.environ.get("CANDELA_EXAMPLES", "")),
                    reason="CANDELA_EXAMPLES is not set")
def test_example_scenes_load_and_describe_themselves():
    s = candela.load(os.path.join(os.environ["CANDELA_EXAMPLES"], "cornell.json"))
    info = s.info()
    assert info.meshes > 0 and info.emissive_materials >= 1
    f = s.render("radiosity", width=32, height=32, aov=["object_id"], patch_area=0.02)
    assert f["object_id"].max() > 0


def test_progress_true_prints_per_stage_without_tqdm(capsys, monkeypatch):
    import builtins
    real_import = builtins.__import__

    def no_tqdm(name, *args, **kwargs):
        if name == "tqdm":
            raise ImportError("no tqdm here")
        return real_import(name, *args, **kwargs)
    monkeypatch.setattr(builtins, "__import__", no_tqdm)
    boxes_scene().render("whitted", width=320, height=240, progress=True)
    err = capsys.readouterr().err
    assert "whitted: 100%" in err
