"""candela: a CPU renderer (rasterizer, Whitted ray tracer, path tracer, photon mapper,
radiosity) that returns numpy arrays.

    import candela
    scene = candela.load("model.glb")                  # or candela.Scene() and add_mesh(...)
    frame = scene.render(width=640, height=480, aov=["depth", "normal", "object_id", "mask"])
    rgb = frame["color"]          # (H, W, 3) float32, linear
    depth = frame["depth"]        # (H, W) float32, +inf where no surface
    png = frame.to_srgb8()        # (H, W, 3) uint8, for imageio / PIL / matplotlib

Every array is top row first and views the renderer's own buffer (no copy). Errors raise
candela.Error (file, line and message as attributes). docs/python.md has the whole API.
"""
from __future__ import annotations

import sys
import warnings

import numpy as np

from . import _candela as _c
from ._candela import (Camera, Cancelled, DirectionalLight, Error, Material, MetalRoughness,
                       Phong, PointLight, SceneInfo, SpotLight, TextureSlot, from_opencv,
                       look_at, orthographic)

__version__ = _c.__version__
__all__ = ["AOVS", "RENDERERS", "Camera", "Cancelled", "DirectionalLight", "Error", "Frame",
           "Material", "MetalRoughness", "Phong", "PointLight", "Scene", "SceneInfo", "SpotLight",
           "TextureSlot", "from_opencv", "load", "load_views", "look_at", "opencv_parameters",
           "orthographic", "project", "to_srgb8"]

AOVS = ("depth", "distance", "normal", "normal_view", "object_id", "triangle_id", "material_id",
        "mask", "albedo", "uv", "overdraw")
RENDERERS = ("raster", "whitted", "path", "photon", "radiosity")


def _enum(enum, value, what):
    """An enum member from itself or its name."""
    if isinstance(value, enum):
        return value
    members = enum.__members__
    if isinstance(value, str) and value in members:
        return members[value]
    raise Error(f"{what}: expected one of {', '.join(members)}, got {value!r}")


class Frame(dict):
    """The arrays of one render by name: "color" ((H, W, 3) float32, linear) and each AOV asked
    for: depth, distance (H, W) float32 (+inf where no surface); normal, normal_view, albedo
    (H, W, 3) float32; uv (H, W, 2); mask (H, W) float32; object_id, triangle_id, material_id,
    overdraw (H, W) uint32 (ids 0 where no surface). Top row first; no copies."""

    def __init__(self, handle):
        super().__init__(handle.arrays())
        self._handle = handle

    @property
    def width(self) -> int:
        return self._handle.width

    @property
    def height(self) -> int:
        return self._handle.height

    @property
    def spp(self) -> int:
        """Samples per pixel taken (a time-budgeted render: as many as fitted)."""
        return self._handle.spp

    @property
    def milliseconds(self) -> float:
        return self._handle.ms

    @property
    def report(self) -> str:
        """What every stage did, as `candela render --stats` prints it."""
        return self._handle.report

    def to_srgb8(self) -> np.ndarray:
        """The colour as (H, W, 3) uint8 sRGB, through the render's exposure and tone curve."""
        return self._handle.to_srgb8()


def to_srgb8(color, exposure: float = 0.0, tonemap: str = "clamp",
             dither: str = "none") -> np.ndarray:
    """Any (H, W, 3) linear colour array to uint8 sRGB (exposure in EV; tonemap clamp, reinhard or
    filmic; dither none, ordered or floyd_steinberg)."""
    return _c.to_srgb8(color, exposure, _enum(_c.ToneCurve, tonemap, "tonemap"),
                       _enum(_c.Dither, dither, "dither"))


def _progress_callable(progress):
    """None, a callable(fraction, stage) -> bool | None, or True: a tqdm bar per stage when tqdm
    is installed, else one line per stage on stderr."""
    if progress is None or progress is False:
        return None, None
    if callable(progress):
        return progress, None
    try:
        from tqdm import tqdm
    except ImportError:
        tqdm = None
    bars = {}

    def report(fraction, stage):
        if tqdm is not None:
            bar = bars.get(stage)
            if bar is None:
                bar = bars[stage] = tqdm(total=100, desc=stage, unit="%", leave=False)
            bar.update(int(fraction * 100) - bar.n)
        else:
            last = bars.get(stage, -1)
            if int(fraction * 10) != last:
                bars[stage] = int(fraction * 10)
                print(f"\r{stage}: {int(fraction * 100):3d}%", end="" if fraction < 1 else "\n",
                      file=sys.stderr, flush=True)
        return True

    def close():
        if tqdm is not None:
            for bar in bars.values():
                bar.close()

    return report, close


def _float3(v, what):
    a = np.asarray(v, dtype=np.float32).reshape(-1)
    if a.size != 3:
        raise Error(f"{what}: expected 3 numbers")
    return tuple(float(x) for x in a)


class Scene:
    """Meshes, materials, textures, lights and a camera; from a file (candela.load) or built here.
    Ids: add_mesh returns the object id (what the object_id AOV holds), add_material the
    material id (material_id AOV), add_texture a texture id for Material texture slots."""

    def __init__(self, _scene=None):
        self._s = _scene if _scene is not None else _c.Scene()

    @staticmethod
    def load(path, camera: str = "", allow_outside_paths: bool = False) -> "Scene":
        return Scene(_c.Scene.load(str(path), _c.LoadOptions(
            camera=camera, allow_outside_paths=allow_outside_paths)))

    @staticmethod
    def demo() -> "Scene":
        return Scene(_c.Scene.demo())

    def copy(self) -> "Scene":
        return Scene(self._s.copy())

    def add_mesh(self, vertices, faces, normals=None, uvs=None, colors=None, material=None,
                 transform=None, name: str = "") -> int:
        """Adds a triangle mesh and an object drawing it; returns the object id.
        vertices (N, 3), faces (M, 3) vertex indices (counter-clockwise front faces; any
        integer dtype, e.g. trimesh's int64), normals (N, 3), uvs (N, 2, v up), colors (N, 3|4)
        linear; material: a Material, a material id, or None (the default material);
        transform: a 4x4 world_from_object matrix (column vectors)."""
        faces = np.asarray(faces)
        if faces.dtype.kind not in "iu":
            raise Error(f"faces: expected integer vertex indices, got {faces.dtype}")
        if faces.size and faces.dtype.kind == "i" and faces.min() < 0:
            raise Error(f"faces: vertex index {int(faces.min())} is negative")
        if faces.size and int(faces.max()) > 0xFFFFFFFF:
            raise Error("faces: vertex indices must fit in 32 bits")
        mesh = self._s.add_mesh(vertices, faces.astype(np.uint32, copy=False), normals, uvs,
                                colors, name)
        return self._s.add_object(mesh, self._material_id(material), transform, name)

    def add_instance(self, object_id: int, transform, material=None) -> int:
        """Another object drawing the mesh of object_id (no copy of the mesh)."""
        info = next((o for o in self._s.info().objects if o.id == object_id), None)
        if info is None:
            raise Error(f"object id {object_id} does not exist")
        material_id = info.material if material is None else self._material_id(material)
        return self._s.add_object(info.mesh, material_id, transform, info.name)

    def _material_id(self, material):
        if material is None:
            return 1
        if isinstance(material, Material):
            return self._s.add_material(material)
        return int(material)

    def add_material(self, material: Material | None = None, **fields) -> int:
        """A Material, or its fields as keywords (base_color=(1, 0, 0), shading="flat", ...)."""
        return self._s.add_material(material if material is not None else Material(**fields))

    def set_material(self, material_id: int, material: Material) -> None:
        self._s.set_material(material_id, material)

    def set_object_material(self, object_id: int, material) -> None:
        self._s.set_object_material(object_id, self._material_id(material))

    def set_object_transform(self, object_id: int, transform) -> None:
        self._s.set_object_transform(object_id, np.asarray(transform, dtype=np.float32))

    def add_texture(self, pixels, srgb: bool = True, name: str = "") -> int:
        """A texture from an (H, W) or (H, W, C) array (C = 1..4), top row first: uint8 (sRGB
        unless srgb=False, as for normal maps) or float (linear)."""
        pixels = np.asarray(pixels)
        if pixels.dtype != np.uint8:
            pixels = pixels.astype(np.float32, copy=False)
        return self._s.add_texture(pixels, srgb, name)

    def add_light(self, light) -> None:
        self._s.add_light(light)

    def clear_lights(self) -> None:
        self._s.clear_lights()

    @property
    def camera(self) -> Camera:
        return self._s.camera

    @camera.setter
    def camera(self, camera: Camera) -> None:
        self._s.camera = camera

    def set_image_size(self, width: int, height: int) -> None:
        self._s.set_image_size(width, height)

    def set_background(self, color) -> None:
        self._s.set_background(_float3(color, "background"))

    def set_ambient_light(self, color) -> None:
        self._s.set_ambient_light(_float3(color, "ambient light"))

    def set_environment(self, radiance=None, image=None, intensity: float = 1.0,
                        rotation_deg: float = 0.0) -> None:
        """Light from every direction for path and photon tracing: a uniform radiance, or an
        equirectangular (H, W, 3) float image (top row = the zenith)."""
        if image is not None:
            self._s.set_environment_map(np.asarray(image, dtype=np.float32), intensity,
                                        rotation_deg)
        else:
            self._s.set_environment(_float3(radiance, "environment"))

    def info(self) -> SceneInfo:
        return self._s.info()

    def render(self, renderer: str = "raster", width: int = 0, height: int = 0, spp: int = 0,
               aov=(), camera: Camera | None = None, threads: int = 0, seed: int = 0,
               antialias: str = "none", max_depth: int = -1, time: float = 0.0,
               exposure: float = 0.0, tonemap: str = "clamp", dither: str = "none",
               progress=None, **options) -> Frame:
        """Renders and returns a Frame (a dict of numpy arrays, with to_srgb8()).
        renderer: raster, whitted, path, photon or radiosity; width, height: 0 takes the scene's
        (or an OpenCV camera's) size; spp: samples per pixel (ray tracers; 0: their default);
        aov: names from candela.AOVS, or "all"; camera: instead of the scene's; threads: 0 all
        cores (the picture is the same for any count); time: seconds of progressive path or
        photon tracing; progress: a callable(fraction, stage) returning False to cancel, or True
        for a tqdm bar. Renderer options as keywords: cull, shading, pixel_filter, accel,
        tessellate, light_pick, photons, caustic_photons, gather, patch_area. Options the
        renderer does not use, and parts of the scene it ignores (a light's attenuation in
        path and photon), give a warning. The GIL is released while it renders."""
        o = _c.RenderOptions()
        o.renderer = _enum(_c.Renderer, renderer, "renderer")
        o.width, o.height, o.spp, o.threads, o.seed = width, height, spp, threads, seed
        o.antialias = _enum(_c.Antialias, antialias, "antialias")
        o.max_depth, o.time_budget_s, o.exposure = max_depth, float(time), exposure
        o.tonemap = _enum(_c.ToneCurve, tonemap, "tonemap")
        o.dither = _enum(_c.Dither, dither, "dither")
        names = AOVS if aov == "all" or (not isinstance(aov, str) and "all" in aov) else \
            ([aov] if isinstance(aov, str) else list(aov))
        o.aovs = [_enum(_c.Aov, "object_id" if n == "id" else n, "aov") for n in names]
        if camera is not None:
            o.camera = camera
        enums = {"cull": _c.Cull, "shading": _c.Shading, "pixel_filter": _c.PixelFilter,
                 "accel": _c.Accel, "light_pick": _c.LightPick}
        plain = ("tessellate", "photons", "caustic_photons", "gather", "patch_area")
        for key, value in options.items():
            if key in enums:
                value = None if value is None else _enum(enums[key], value, key)
            elif key not in plain:
                raise TypeError(f"render() got an unexpected keyword argument '{key}'")
            setattr(o, key, value)
        for name in o.unused():
            warnings.warn(f"candela: {name} does not apply to the {renderer} renderer (ignored)",
                          stacklevel=2)
        for sentence in self._s.ignored_features(o.renderer):
            warnings.warn(f"candela: {sentence}", stacklevel=2)
        report, close = _progress_callable(progress)
        try:
            return Frame(self._s.render(o, report))
        finally:
            if close:
                close()


def load(path, camera: str = "", allow_outside_paths: bool = False) -> Scene:
    """A scene file (.json), a glTF model (.gltf, .glb) or an OBJ mesh (.obj); models without a
    camera get one framing them, and a light when they have none."""
    return Scene.load(path, camera, allow_outside_paths)


def load_views(path, aspect: float = 4.0 / 3.0) -> list:
    """The cameras of a views file ({"views": [camera, ...]}, docs/scene-format.md)."""
    return _c.load_views(str(path), aspect)


def opencv_parameters(camera: Camera, width: int, height: int):
    """(K, R, t) of a perspective or OpenCV camera for a width x height image: a world point X
    lands on pixel K (R X + t) (divided by its z), the top-left pixel's centre at (0, 0)."""
    return _c.opencv_parameters(camera, width, height)


def project(camera: Camera, point, width: int, height: int) -> tuple:
    """(u, v, depth) of a world point: OpenCV pixel coordinates and view depth."""
    return tuple(_c.project(camera, _float3(point, "point"), width, height))
