"""Evaluated depsgraph -> native Scene and Camera, with no per-vertex Python loops.

Only translation happens here: meshes through loop_triangles and foreach_get,
materials as diffuse albedo, lights and the camera with Blender's own values.
"""
import numpy as np

DEFAULT_ALBEDO = (0.8, 0.8, 0.8)  # Cycles' default surface
GEOMETRY_TYPES = {"MESH", "CURVE", "SURFACE", "META", "FONT"}


def material_albedo(material):
    """A Diffuse BSDF's Color or a Principled BSDF's Base Color when it feeds the
    material output, else the viewport colour `diffuse_color`."""
    if material is None:
        return DEFAULT_ALBEDO
    if material.use_nodes and material.node_tree:
        out = next((n for n in material.node_tree.nodes
                    if n.type == "OUTPUT_MATERIAL" and n.is_active_output), None)
        if out and out.inputs["Surface"].is_linked:
            node = out.inputs["Surface"].links[0].from_node
            socket = {"BSDF_DIFFUSE": "Color", "BSDF_PRINCIPLED": "Base Color"}.get(node.type)
            if socket:
                return tuple(node.inputs[socket].default_value[:3])
    return tuple(material.diffuse_color[:3])


def volume_only(material):
    """Whether a material's active output has a Volume shader and no Surface:
    Cycles renders it as a volume, which this engine cannot."""
    if material is None or not material.use_nodes or not material.node_tree:
        return False
    out = next((n for n in material.node_tree.nodes if n.type == "OUTPUT_MATERIAL" and n.is_active_output), None)
    return bool(out and not out.inputs["Surface"].is_linked and out.inputs["Volume"].is_linked)


class Materials:
    """Global material table: one entry per Blender material used. Entries
    keep their index for the table's life (meshes store them), and every
    lookup refreshes the albedo (a colour edit needs no mesh export)."""

    def __init__(self):
        self.index = {}
        self.albedo = [DEFAULT_ALBEDO]  # 0: objects without material

    def lookup(self, material):
        if material is None:
            return 0
        key = material.name_full
        if key not in self.index:
            self.index[key] = len(self.albedo)
            self.albedo.append(DEFAULT_ALBEDO)
        self.albedo[self.index[key]] = material_albedo(material)
        return self.index[key]

    def array(self):
        return np.asarray(self.albedo, dtype=np.float32).reshape(-1, 3)


def mesh_arrays(obj, materials):
    """positions (N,3), triangles (M,3), per-corner normals (M,3,3) and global
    material indices (M,) of an evaluated object, or None if it has no faces."""
    mesh = obj.to_mesh()
    try:
        mesh.calc_loop_triangles()
        if hasattr(mesh, "calc_normals_split"):  # Blender < 4.1
            mesh.calc_normals_split()
        n_tri = len(mesh.loop_triangles)
        if n_tri == 0:
            return None
        positions = np.empty(len(mesh.vertices) * 3, np.float32)
        mesh.vertices.foreach_get("co", positions)
        triangles = np.empty(n_tri * 3, np.int32)
        mesh.loop_triangles.foreach_get("vertices", triangles)
        normals = np.empty(n_tri * 9, np.float32)
        mesh.loop_triangles.foreach_get("split_normals", normals)
        slots = np.empty(n_tri, np.int32)
        mesh.loop_triangles.foreach_get("material_index", slots)
        slot_table = np.array([materials.lookup(s.material) for s in obj.material_slots] or [0],
                              dtype=np.uint32)
        material_indices = slot_table[np.clip(slots, 0, len(slot_table) - 1)]
        return (positions.reshape(-1, 3), triangles.view(np.uint32).reshape(-1, 3),
                normals.reshape(-1, 3, 3), material_indices)
    finally:
        obj.to_mesh_clear()


def light_arguments(obj, matrix):
    """Keyword arguments of Scene.add_light for a Blender light object."""
    light = obj.data
    cycles = getattr(light, "cycles", None)
    kw = dict(type=light.type, matrix=matrix, color=tuple(light.color), power=float(light.energy),
              cast_shadow=bool(getattr(cycles, "cast_shadow", light.use_shadow)), name=obj.name)
    if light.type == "AREA":
        kw.update(shape=light.shape, size=float(light.size), size_y=float(light.size_y))
    elif light.type in {"POINT", "SPOT"}:
        kw.update(radius=float(light.shadow_soft_size))
        if light.type == "SPOT":
            kw.update(spot_size=float(light.spot_size), spot_blend=float(light.spot_blend))
    elif light.type == "SUN":
        kw.update(angle=float(light.angle))
    return kw


def mesh_key(obj):
    """Objects without modifiers share their evaluated mesh (linked
    duplicates, collection instances); materials linked to the object make
    otherwise equal meshes differ."""
    return (obj.data.name if obj.data else "", obj.name if obj.modifiers else "",
            tuple(s.material.name_full if s.material else "" for s in obj.material_slots))


def same_array(a, b):
    """Equal arrays; floats within 1e-6 (Blender's split normals differ in
    the last bits from one evaluation to the next)."""
    if a.shape != b.shape:
        return False
    if a.dtype.kind == "f":
        return bool(np.allclose(a, b, rtol=0.0, atol=1e-6))
    return bool(np.array_equal(a, b))


class Exporter:
    """Keeps a native Scene in step with a depsgraph across syncs, so that the
    viewport and animation frames upload only what changed: instances and
    lights are rebuilt on every sync (cheap), a mesh is exported again only
    when its geometry changed (`dirty`), and uploaded only when its arrays
    differ from the previous ones (the native scene keeps the GPU copy of an
    unchanged mesh)."""

    def __init__(self, native):
        self.native = native
        self.scene = native.Scene()
        self.meshes = {}   # mesh key -> (native mesh id or None, arrays)
        self.materials = Materials()
        self.lights = []
        self.warnings = []
        self.exported_meshes = 0  # meshes read from Blender by the last sync

    def sync(self, depsgraph, dirty=None):
        """dirty: names of objects and data whose geometry changed (None: all)."""
        scene, materials = self.scene, self.materials
        scene.clear_instances()
        scene.clear_lights()
        self.lights, self.warnings, self.exported_meshes = [], [], 0
        seen = set()
        for inst in depsgraph.object_instances:
            obj = inst.object
            matrix = np.array(inst.matrix_world, dtype=np.float32)
            if obj.type == "LIGHT":
                try:
                    scene.add_light(**light_arguments(obj, matrix))
                    self.lights.append(obj.name)
                except ValueError as e:
                    self.warnings.append(f"light '{obj.name}' skipped: {e}")
                continue
            if obj.type not in GEOMETRY_TYPES:
                continue
            camera_visible = bool(getattr(obj, "visible_camera", True))
            cast_shadow = bool(getattr(obj, "visible_shadow", True))
            if not camera_visible and not cast_shadow:
                continue
            slots = [slot.material for slot in obj.material_slots]
            if slots and all(volume_only(m) for m in slots):
                self.warnings.append(f"object '{obj.name}' left out: its material is a volume "
                                     "(no surface shader), and volumes are not rendered")
                continue
            if not np.isfinite(matrix).all():
                self.warnings.append(f"object '{obj.name}' skipped: its transform is not finite")
                continue
            key = mesh_key(obj)
            stale = dirty is None or key[0] in dirty or obj.name in dirty
            if key not in seen and (key not in self.meshes or stale):
                arrays = mesh_arrays(obj, materials)
                self.exported_meshes += 1
                self._store(key, arrays, obj.name)
            elif key not in seen:
                for slot in obj.material_slots:  # refresh their albedo
                    materials.lookup(slot.material)
            seen.add(key)
            mesh_id = self.meshes[key][0]
            if mesh_id is not None:
                scene.add_instance(mesh_id, matrix, cast_shadow=cast_shadow, camera_visible=camera_visible)
        for key in [k for k in self.meshes if k not in seen]:
            mesh_id = self.meshes.pop(key)[0]
            if mesh_id is not None:
                scene.remove_mesh(mesh_id)
        scene.set_materials(materials.array())
        return scene, self.lights, self.warnings

    def _store(self, key, arrays, name):
        old_id, old_arrays = self.meshes.get(key, (None, None))
        if arrays is None:
            if old_id is not None:
                self.scene.remove_mesh(old_id)
            self.meshes[key] = (None, None)
            return
        if old_id is not None and all(same_array(a, b) for a, b in zip(arrays, old_arrays)):
            return  # unchanged: nothing to upload
        try:
            if old_id is None:
                mesh_id = self.scene.add_mesh(*arrays)
            else:
                self.scene.update_mesh(old_id, *arrays)
                mesh_id = old_id
            self.meshes[key] = (mesh_id, arrays)
        except ValueError as e:
            self.warnings.append(f"object '{name}' skipped: {e}")
            self.meshes[key] = (old_id, old_arrays) if old_id is not None else (None, None)


def export_scene(native, depsgraph):
    """Returns (native.Scene, light names, warnings)."""
    return Exporter(native).sync(depsgraph)


def render_size(scene):
    r = scene.render
    return (max(1, int(r.resolution_x * r.resolution_percentage / 100)),
            max(1, int(r.resolution_y * r.resolution_percentage / 100)))


def camera_warnings(depsgraph):
    """What the render cannot do of the scene camera."""
    cam = depsgraph.scene.camera
    if cam is not None and getattr(cam.data, "type", "PERSP") == "PANO":
        return [f"camera '{cam.name}' is panoramic, which a rasteriser cannot render: "
                "rendered with its perspective lens"]
    return []


def export_camera(native, depsgraph, width, height):
    """native.Camera of the scene camera, with Blender's own projection
    (sensor fit, shift, clipping, orthographic scale)."""
    scene = depsgraph.scene
    if scene.camera is None:
        raise RuntimeError("the scene has no camera")
    cam = scene.camera.evaluated_get(depsgraph)
    if not np.isfinite(np.array(cam.matrix_world)).all():
        raise RuntimeError(f"the camera '{cam.name}' has a transform that is not finite")
    r = scene.render
    projection = cam.calc_matrix_camera(depsgraph, x=width, y=height,
                                        scale_x=r.pixel_aspect_x, scale_y=r.pixel_aspect_y)
    view = cam.matrix_world.inverted()
    return native.Camera(np.array(view, np.float32), np.array(projection, np.float32), width, height)
