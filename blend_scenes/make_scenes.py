"""Generates the bundled scenes. Run:
    blender -b --factory-startup --python blend_scenes/make_scenes.py -- blend_scenes [NAME ...]
(NAME: the scenes to write, all by default).
Every material is a Diffuse BSDF, so a Cycles direct-light-only render is the
exact reference for this engine. The world is black.
"""
import math
import os
import sys

import bpy
from mathutils import Vector

ARGS = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
OUT = os.path.abspath(ARGS[0] if ARGS else os.path.dirname(__file__))
ONLY = set(ARGS[1:])


def reset(resolution=(640, 480)):
    bpy.ops.wm.read_factory_settings(use_empty=True)
    sc = bpy.context.scene
    sc.render.resolution_x, sc.render.resolution_y = resolution
    sc.render.resolution_percentage = 100
    sc.view_settings.view_transform = "Standard"
    world = bpy.data.worlds.new("Black")
    world.color = (0, 0, 0)
    world.use_nodes = True
    world.node_tree.nodes["Background"].inputs["Color"].default_value = (0, 0, 0, 1)
    sc.world = world
    return sc


def diffuse(name, color):
    m = bpy.data.materials.new(name)
    m.use_nodes = True
    nt = m.node_tree
    nt.nodes.clear()
    d = nt.nodes.new("ShaderNodeBsdfDiffuse")
    d.inputs["Color"].default_value = (*color, 1.0)
    o = nt.nodes.new("ShaderNodeOutputMaterial")
    nt.links.new(d.outputs[0], o.inputs["Surface"])
    m.diffuse_color = (*color, 1.0)
    return m


def assign(obj, material, smooth=False):
    obj.data.materials.append(material)
    if smooth:
        for p in obj.data.polygons:
            p.use_smooth = True
    return obj


def floor(size=12.0, color=(0.8, 0.8, 0.8)):
    bpy.ops.mesh.primitive_plane_add(size=size)
    return assign(bpy.context.object, diffuse("Floor", color))


def area_light(location, target, size, power, shape="SQUARE", size_y=None):
    data = bpy.data.lights.new("Area", "AREA")
    data.shape, data.size, data.energy = shape, size, power
    if size_y is not None:
        data.size_y = size_y
    obj = bpy.data.objects.new("Area", data)
    obj.location = location
    aim(obj, target)
    bpy.context.scene.collection.objects.link(obj)
    return obj


def light(kind, name, location, target, power, color=(1.0, 1.0, 1.0), **props):
    """A light of any type; props are bpy.types.*Light attributes."""
    data = bpy.data.lights.new(name, kind)
    data.energy, data.color = power, color
    for k, v in props.items():
        setattr(data, k, v)
    obj = bpy.data.objects.new(name, data)
    obj.location = location
    aim(obj, target)
    bpy.context.scene.collection.objects.link(obj)
    return obj


def props_scene(mat):
    """Objects whose shadows fall in every direction around the origin."""
    bpy.ops.mesh.primitive_cube_add(size=0.8, location=(1.0, 0.3, 0.4), rotation=(0, 0, 0.3))
    assign(bpy.context.object, mat)
    bpy.ops.mesh.primitive_uv_sphere_add(radius=0.4, location=(-0.9, -0.6, 0.7))
    assign(bpy.context.object, mat, smooth=True)
    bpy.ops.mesh.primitive_cylinder_add(radius=0.12, depth=1.2, location=(-0.2, 1.1, 0.6))
    assign(bpy.context.object, mat, smooth=True)
    bpy.ops.mesh.primitive_torus_add(major_radius=0.35, minor_radius=0.08, location=(0.5, -1.2, 0.9),
                                     rotation=(0.6, 0.0, 0.0))
    assign(bpy.context.object, mat, smooth=True)


def point_scene():
    """A point light among objects: shadows cross the cube map's face borders."""
    reset()
    floor()
    props_scene(diffuse("Objects", (0.75, 0.7, 0.6)))
    light("POINT", "Point", (0.0, 0.0, 1.7), (0, 0, 0), 300.0, shadow_soft_size=0.15)
    camera((0.0, -6.0, 5.0), (0, 0, 0.3), lens=32.0)
    save("light_point")


def spot_scene():
    reset()
    floor()
    props_scene(diffuse("Objects", (0.7, 0.75, 0.6)))
    light("SPOT", "Spot", (1.8, -1.6, 3.2), (0, 0, 0), 1200.0, shadow_soft_size=0.25,
          spot_size=math.radians(70.0), spot_blend=0.25)
    camera((0.0, -6.0, 5.0), (0, 0, 0.3), lens=32.0)
    save("light_spot")


def sun_scene():
    reset()
    floor()
    props_scene(diffuse("Objects", (0.6, 0.7, 0.75)))
    light("SUN", "Sun", (0.0, 0.0, 5.0), (3.0, 2.0, 0), 3.0, angle=math.radians(10.0))
    camera((0.0, -6.0, 5.0), (0, 0, 0.3), lens=32.0)
    save("light_sun")


def disk_scene():
    reset()
    floor()
    props_scene(diffuse("Objects", (0.7, 0.7, 0.7)))
    light("AREA", "Disk", (-0.8, -0.8, 3.0), (0, 0, 0), 400.0, shape="DISK", size=1.4)
    camera((0.0, -6.0, 5.0), (0, 0, 0.3), lens=32.0)
    save("light_disk")


def mixed_scene():
    """Several lights of different types and colours."""
    reset()
    floor()
    props_scene(diffuse("Objects", (0.7, 0.7, 0.7)))
    light("AREA", "Ellipse", (1.5, -1.0, 3.0), (0, 0, 0), 300.0, color=(1.0, 0.8, 0.6),
          shape="ELLIPSE", size=1.6, size_y=0.6)
    light("POINT", "Point", (-1.2, 0.8, 1.8), (0, 0, 0), 150.0, color=(0.6, 0.8, 1.0), shadow_soft_size=0.1)
    light("SUN", "Sun", (0.0, 0.0, 5.0), (-0.8, 1.0, 0), 1.0, color=(1.0, 1.0, 0.9), angle=math.radians(4.0))
    camera((0.0, -6.0, 5.0), (0, 0, 0.3), lens=32.0)
    save("lights_mixed")


def aim(obj, target):
    direction = Vector(target) - Vector(obj.location)
    obj.rotation_euler = direction.to_track_quat("-Z", "Y").to_euler()


def camera(location, target, lens=40.0):
    data = bpy.data.cameras.new("Camera")
    data.lens = lens
    obj = bpy.data.objects.new("Camera", data)
    obj.location = location
    aim(obj, target)
    bpy.context.scene.collection.objects.link(obj)
    bpy.context.scene.camera = obj
    return obj


def save(name):
    path = os.path.join(OUT, name + ".blend")
    bpy.ops.wm.save_as_mainfile(filepath=path, compress=True)
    print("wrote", path)


def default_scene():
    reset()
    floor()
    bpy.ops.mesh.primitive_monkey_add(location=(0, 0, 1.0), rotation=(0, 0, math.radians(-30)))
    monkey = bpy.context.object
    monkey.modifiers.new("Subdivision", "SUBSURF").levels = 1
    assign(monkey, diffuse("Monkey", (0.8, 0.3, 0.2)), smooth=True)
    bpy.ops.mesh.primitive_cube_add(size=1.0, location=(-2.0, 1.0, 0.5), rotation=(0, 0, 0.4))
    assign(bpy.context.object, diffuse("Cube", (0.2, 0.4, 0.8)))
    bpy.ops.mesh.primitive_uv_sphere_add(radius=0.6, location=(1.8, 1.2, 0.6))
    assign(bpy.context.object, diffuse("Sphere", (0.3, 0.7, 0.3)), smooth=True)
    pillar = diffuse("Pillar", (0.7, 0.7, 0.6))
    for x in (-1.2, 1.2):
        bpy.ops.mesh.primitive_cylinder_add(radius=0.15, depth=2.5, location=(x, -1.6, 1.25))
        assign(bpy.context.object, pillar, smooth=True)
    area_light((1.5, -1.0, 4.5), (0, 0, 0), size=1.5, power=250.0)
    camera((6.5, -6.5, 4.8), (0, 0, 0.7))
    save("default")


def contact_scene():
    reset()
    floor()
    mat = diffuse("Objects", (0.8, 0.8, 0.8))
    for i, (x, y) in enumerate([(-1.5, 0), (0, 0), (1.5, 0)]):
        bpy.ops.mesh.primitive_cube_add(size=0.8, location=(x, y, 0.4), rotation=(0, 0, 0.3 * i))
        assign(bpy.context.object, mat)
    bpy.ops.mesh.primitive_uv_sphere_add(radius=0.5, location=(0, 1.5, 0.5), segments=48, ring_count=24)
    assign(bpy.context.object, mat, smooth=True)
    bpy.ops.mesh.primitive_torus_add(location=(-1.2, 1.6, 0.25), major_radius=0.5, minor_radius=0.25)
    assign(bpy.context.object, mat, smooth=True)
    area_light((3.0, -2.0, 3.0), (0, 0.5, 0), size=0.4, power=300.0)
    camera((4.0, -5.0, 3.5), (0, 0.4, 0.3))
    save("contact")


def thin_scene():
    reset()
    floor()
    mat = diffuse("Bars", (0.9, 0.8, 0.5))
    for i in range(9):  # a fence of thin bars
        bpy.ops.mesh.primitive_cube_add(size=1.0, location=(-2.0 + 0.5 * i, 0, 0.9))
        bpy.context.object.scale = (0.03, 0.03, 1.8)
        assign(bpy.context.object, mat)
    bpy.ops.mesh.primitive_cube_add(size=1.0, location=(0, 0, 1.8))
    bpy.context.object.scale = (4.2, 0.03, 0.03)
    assign(bpy.context.object, mat)
    bpy.ops.mesh.primitive_grid_add(x_subdivisions=12, y_subdivisions=12, size=1.5, location=(0, 1.8, 1.0))
    grid = bpy.context.object
    grid.modifiers.new("Wire", "WIREFRAME").thickness = 0.02
    assign(grid, mat)
    area_light((0.0, -2.5, 4.0), (0, 0.5, 0), size=1.2, size_y=0.5, power=500.0, shape="RECTANGLE")
    camera((3.5, -6.0, 3.0), (0, 0.5, 0.6))
    save("thin")


def large_penumbra_scene():
    reset()
    floor()
    mat = diffuse("Objects", (0.7, 0.7, 0.8))
    bpy.ops.mesh.primitive_uv_sphere_add(radius=0.5, location=(-0.8, 0, 1.4))
    assign(bpy.context.object, mat, smooth=True)
    bpy.ops.mesh.primitive_cube_add(size=0.7, location=(0.9, 0.3, 1.0), rotation=(0.3, 0.2, 0.5))
    assign(bpy.context.object, mat)
    bpy.ops.mesh.primitive_cylinder_add(radius=0.1, depth=1.6, location=(0.0, -1.0, 0.8))
    assign(bpy.context.object, mat, smooth=True)
    area_light((0.0, 0.0, 2.8), (0, 0, 0), size=3.0, power=1500.0)
    camera((0.0, -6.5, 4.5), (0, 0, 0.5))
    save("large_penumbra")


if __name__ == "__main__":
    scenes = {"default": default_scene, "contact": contact_scene, "thin": thin_scene,
              "large_penumbra": large_penumbra_scene, "light_point": point_scene, "light_spot": spot_scene,
              "light_sun": sun_scene, "light_disk": disk_scene, "lights_mixed": mixed_scene}
    for name, make in scenes.items():
        if not ONLY or name in ONLY:
            make()
