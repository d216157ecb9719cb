"""Draws weft materials with Mesa's desktop OpenGL 4.5 (llvmpipe, headless through EGL) from
the manifest alone, as an engine would: the GLSL 450 files of a variant, the vertex layout,
the uniform blocks at their binding points, each texture's fallback on its unit with its
sampler state, every pass with its blend, cull (the GL target's front face), depth compare
and write, instanced shells. The uniform bytes, the mesh and the draw order come from
weft-runtime (`runtime/tests/desktop_gl.rs` writes them with the reference picture); this
script writes the picture GL draws, so the test can compare the two.
Usage: python3 tests/gl_draw.py PACKET_DIR (packet.json in it; writes NAME.gl.f32 per draw)."""

import ctypes
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import gl_check  # noqa: E402  (the EGL context and program helpers)
from OpenGL import GL  # noqa: E402

BLEND = {"zero": GL.GL_ZERO, "one": GL.GL_ONE, "src": GL.GL_SRC_COLOR, "one-minus-src": GL.GL_ONE_MINUS_SRC_COLOR,
         "src-alpha": GL.GL_SRC_ALPHA, "one-minus-src-alpha": GL.GL_ONE_MINUS_SRC_ALPHA, "dst": GL.GL_DST_COLOR,
         "one-minus-dst": GL.GL_ONE_MINUS_DST_COLOR, "dst-alpha": GL.GL_DST_ALPHA,
         "one-minus-dst-alpha": GL.GL_ONE_MINUS_DST_ALPHA}
OP = {"add": GL.GL_FUNC_ADD, "subtract": GL.GL_FUNC_SUBTRACT, "reverse-subtract": GL.GL_FUNC_REVERSE_SUBTRACT,
      "min": GL.GL_MIN, "max": GL.GL_MAX}
COMPARE = {"less-equal": GL.GL_LEQUAL}
WRAP = {"repeat": GL.GL_REPEAT, "clamp-to-edge": GL.GL_CLAMP_TO_EDGE, "mirror-repeat": GL.GL_MIRRORED_REPEAT}
FALLBACK = {"black": (0, 0, 0, 255), "grey": (128, 128, 128, 255), "normal": (128, 128, 255, 255),
            "white": (255, 255, 255, 255)}


def texture(unit, rgba, srgb, sampler):
    GL.glActiveTexture(GL.GL_TEXTURE0 + unit)
    t = GL.glGenTextures(1)
    GL.glBindTexture(GL.GL_TEXTURE_2D, t)
    data = (ctypes.c_ubyte * 4)(*rgba)
    GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_SRGB8_ALPHA8 if srgb else GL.GL_RGBA8, 1, 1, 0, GL.GL_RGBA,
                    GL.GL_UNSIGNED_BYTE, data)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAX_LEVEL, 0)
    linear = sampler["min_filter"] == "linear"
    mip = {("linear", True): GL.GL_LINEAR_MIPMAP_LINEAR, ("linear", False): GL.GL_NEAREST_MIPMAP_LINEAR,
           ("nearest", True): GL.GL_LINEAR_MIPMAP_NEAREST, ("nearest", False): GL.GL_NEAREST_MIPMAP_NEAREST}
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, mip[(sampler["mipmap_filter"], linear)])
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER,
                       GL.GL_LINEAR if sampler["mag_filter"] == "linear" else GL.GL_NEAREST)
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_S, WRAP[sampler["address_mode_u"]])
    GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_WRAP_T, WRAP[sampler["address_mode_v"]])


def ubo(binding, data):
    b = GL.glGenBuffers(1)
    GL.glBindBuffer(GL.GL_UNIFORM_BUFFER, b)
    GL.glBufferData(GL.GL_UNIFORM_BUFFER, len(data), data, GL.GL_STATIC_DRAW)
    GL.glBindBufferBase(GL.GL_UNIFORM_BUFFER, binding, b)


def draw(packet_dir, job, manifest, lib):
    m = next(x for x in manifest["materials"] if x["name"] == job["material"])
    v = next(x for x in m["variants"] if x["key"] == job["key"])
    conv = manifest["conventions"]["glsl"]
    engine = manifest["engine"]
    slots = {r["name"]: r for r in engine["resources"]}
    vs, fs = (open(os.path.join(lib, m["name"], m["files"][i])).read() for i in v["files"]["glsl"])
    program = gl_check.link(vs, fs, job["name"])
    GL.glUseProgram(program)
    first = GL.glGetUniformLocation(program, "naga_vs_first_instance")
    if first >= 0:
        GL.glUniform1ui(first, 0)
    read = lambda name: open(os.path.join(packet_dir, name), "rb").read()  # noqa: E731
    size = job["size"]
    fbo = GL.glGenFramebuffers(1)
    GL.glBindFramebuffer(GL.GL_FRAMEBUFFER, fbo)
    color = GL.glGenRenderbuffers(1)
    GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, color)
    GL.glRenderbufferStorage(GL.GL_RENDERBUFFER, GL.GL_RGBA32F, size, size)
    GL.glFramebufferRenderbuffer(GL.GL_FRAMEBUFFER, GL.GL_COLOR_ATTACHMENT0, GL.GL_RENDERBUFFER, color)
    depth = GL.glGenRenderbuffers(1)
    GL.glBindRenderbuffer(GL.GL_RENDERBUFFER, depth)
    GL.glRenderbufferStorage(GL.GL_RENDERBUFFER, GL.GL_DEPTH_COMPONENT32F, size, size)
    GL.glFramebufferRenderbuffer(GL.GL_FRAMEBUFFER, GL.GL_DEPTH_ATTACHMENT, GL.GL_RENDERBUFFER, depth)
    GL.glViewport(0, 0, size, size)
    GL.glClearColor(0, 0, 0, 0)
    GL.glClearDepth(1.0)
    GL.glDepthMask(GL.GL_TRUE)
    GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
    # The vertex buffer as the manifest lays it out.
    vao = GL.glGenVertexArrays(1)
    GL.glBindVertexArray(vao)
    vbo = GL.glGenBuffers(1)
    GL.glBindBuffer(GL.GL_ARRAY_BUFFER, vbo)
    vertices = read(job["vertices"])
    GL.glBufferData(GL.GL_ARRAY_BUFFER, len(vertices), vertices, GL.GL_STATIC_DRAW)
    layout = engine["vertex_layout"]
    for a in layout["attributes"]:
        GL.glEnableVertexAttribArray(a["location"])
        GL.glVertexAttribPointer(a["location"], int(a["format"][-1]), GL.GL_FLOAT, GL.GL_FALSE, layout["stride"],
                                 ctypes.c_void_p(a["offset"]))
    ibo = GL.glGenBuffers(1)
    GL.glBindBuffer(GL.GL_ELEMENT_ARRAY_BUFFER, ibo)
    indices = read(job["indices"])
    GL.glBufferData(GL.GL_ELEMENT_ARRAY_BUFFER, len(indices), indices, GL.GL_STATIC_DRAW)
    # Resources: the blocks at their binding points, textures (fallbacks) on their units.
    ubo(slots["frame"]["gl"], read(job["frame"]))
    if m["uniform_block"]:
        ubo(m["uniform_block"]["group"], read(job["block"]))
    env = slots["environment_sampler"]["sampler"]
    texture(slots["environment"]["gl"], FALLBACK["black"], False, env)
    for t in m["textures"]:
        texture(t["unit"], FALLBACK[t["fallback"]], t["color"] == "srgb", t["sampler"])
    GL.glEnable(GL.GL_DEPTH_TEST)
    GL.glFrontFace(GL.GL_CW if conv["front_face"] == "cw" else GL.GL_CCW)
    passes = m["passes"][v["passes"]]
    for d in job["draws"]:
        p = passes[d["pass"]]
        ubo(slots["draw"]["gl"], read(d["bytes"]))
        if p["blend"]:
            c, a = p["blend"]["color"], p["blend"]["alpha"]
            GL.glEnable(GL.GL_BLEND)
            GL.glBlendFuncSeparate(BLEND[c["src"]], BLEND[c["dst"]], BLEND[a["src"]], BLEND[a["dst"]])
            GL.glBlendEquationSeparate(OP[c["op"]], OP[a["op"]])
        else:
            GL.glDisable(GL.GL_BLEND)
        if p["cull"] == "none":
            GL.glDisable(GL.GL_CULL_FACE)
        else:
            GL.glEnable(GL.GL_CULL_FACE)
            GL.glCullFace(GL.GL_BACK if p["cull"] == "back" else GL.GL_FRONT)
        GL.glDepthFunc(COMPARE[p["depth_compare"]])
        GL.glDepthMask(GL.GL_TRUE if p["depth_write"] else GL.GL_FALSE)
        GL.glDrawElementsInstanced(GL.GL_TRIANGLES, len(indices) // 4, GL.GL_UNSIGNED_INT, None, d["instances"])
    # Rows as GL stores them: naga's y flip makes the first row the top of the picture.
    pixels = (ctypes.c_float * (size * size * 4))()
    GL.glReadPixels(0, 0, size, size, GL.GL_RGBA, GL.GL_FLOAT, pixels)
    open(os.path.join(packet_dir, job["name"] + ".gl.f32"), "wb").write(bytes(pixels))
    error = GL.glGetError()
    if error != GL.GL_NO_ERROR:
        raise RuntimeError(f"{job['name']}: GL error 0x{error:x}")


def main(packet_dir):
    renderer = gl_check.context()
    packet = json.load(open(os.path.join(packet_dir, "packet.json")))
    manifest = json.load(open(os.path.join(packet["library"], "manifest.json")))
    for job in packet["jobs"]:
        draw(packet_dir, job, manifest, packet["library"])
    print(f"{renderer}: drew {len(packet['jobs'])}")


if __name__ == "__main__":
    main(sys.argv[1])
