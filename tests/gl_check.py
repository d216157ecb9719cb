"""Desktop OpenGL 4.5 (Mesa's real GL compiler, llvmpipe, headless through EGL without a
surface) against a weft library: every GLSL 450 program of every variant compiles and links;
every uniform block and sampler the manifest's `gl_names` lists resolves (or, for the
injected `naga_vs_first_instance`, is one the manifest marks droppable); each block's
binding point is its resource's `gl` and each sampler's unit the environment's `gl` or the
texture's `unit`, as the files' layout(binding) set them; every std140 member offset GL
reports is the manifest's. Prints one summary line "PROGRAMS BLOCKS SAMPLERS OFFSETS DROPPED".
Usage: python3 tests/gl_check.py LIBRARY_DIR (needs PyOpenGL, libegl1, libgl1-mesa-dri)."""

import ctypes
import json
import os
import sys

os.environ.setdefault("PYOPENGL_PLATFORM", "egl")
os.environ.setdefault("EGL_PLATFORM", "surfaceless")
from OpenGL import EGL, GL  # noqa: E402


def context():
    dpy = EGL.eglGetDisplay(EGL.EGL_DEFAULT_DISPLAY)
    major, minor = EGL.EGLint(), EGL.EGLint()
    if not EGL.eglInitialize(dpy, ctypes.pointer(major), ctypes.pointer(minor)):
        sys.exit("EGL does not initialise (install libegl1 and libgl1-mesa-dri)")
    EGL.eglBindAPI(EGL.EGL_OPENGL_API)
    attrs = (EGL.EGLint * 7)(
        EGL.EGL_CONTEXT_MAJOR_VERSION, 4, EGL.EGL_CONTEXT_MINOR_VERSION, 5,
        EGL.EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL.EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL.EGL_NONE)
    ctx = EGL.eglCreateContext(dpy, None, EGL.EGL_NO_CONTEXT, attrs)
    if not ctx or not EGL.eglMakeCurrent(dpy, EGL.EGL_NO_SURFACE, EGL.EGL_NO_SURFACE, ctx):
        sys.exit("no OpenGL 4.5 core context without a surface")
    return GL.glGetString(GL.GL_RENDERER).decode()


def shader(kind, text, label):
    s = GL.glCreateShader(kind)
    GL.glShaderSource(s, text)
    GL.glCompileShader(s)
    if not GL.glGetShaderiv(s, GL.GL_COMPILE_STATUS):
        raise RuntimeError(f"{label}: {GL.glGetShaderInfoLog(s).decode()}")
    return s


def link(vs, fs, label):
    p = GL.glCreateProgram()
    for s in (shader(GL.GL_VERTEX_SHADER, vs, label), shader(GL.GL_FRAGMENT_SHADER, fs, label)):
        GL.glAttachShader(p, s)
    GL.glLinkProgram(p)
    if not GL.glGetProgramiv(p, GL.GL_LINK_STATUS):
        raise RuntimeError(f"{label}: link: {GL.glGetProgramInfoLog(p).decode()}")
    return p


def block_parameter(p, index, name):
    out = (GL.GLint * 1)()
    GL.glGetActiveUniformBlockiv(p, index, name, out)
    return out[0]


def block_offsets(p, index):
    """Member name (after the block instance's name) -> offset, for a block's active uniforms."""
    count = block_parameter(p, index, GL.GL_UNIFORM_BLOCK_ACTIVE_UNIFORMS)
    indices = (GL.GLint * count)()
    GL.glGetActiveUniformBlockiv(p, index, GL.GL_UNIFORM_BLOCK_ACTIVE_UNIFORM_INDICES, indices)
    out = {}
    for i in indices:
        buf = ctypes.create_string_buffer(512)
        length = (GL.GLsizei * 1)()
        GL.glGetActiveUniformName(p, i, 512, length, buf)
        name = buf.value.decode()
        offset = (GL.GLint * 1)()
        GL.glGetActiveUniformsiv(p, 1, (GL.GLuint * 1)(i), GL.GL_UNIFORM_OFFSET, offset)
        out[name.split(".", 1)[1] if "." in name else name] = offset[0]
    return out


def check_offsets(offsets, layout, label):
    checked = 0
    for f in layout["fields"]:
        if f["name"].startswith("_pad"):
            continue
        found = [o for n, o in offsets.items()
                 if n in (f["name"], f["name"] + "_", f["name"] + "[0]") or n.startswith(f["name"] + "[0].")]
        if not found:
            raise RuntimeError(f"{label}: member {f['name']} is not in the GL block ({sorted(offsets)})")
        if min(found) != f["offset"]:
            raise RuntimeError(f"{label}: {f['name']} is at {min(found)} in GL, {f['offset']} in the manifest")
        checked += 1
    return checked


def main(lib):
    renderer = context()
    manifest = json.load(open(os.path.join(lib, "manifest.json")))
    engine = manifest["engine"]
    slots = {r["name"]: r.get("gl") for r in engine["resources"]}
    droppable = {r["name"] for r in manifest["conventions"]["glsl"]["injected"] if r["droppable"]}
    programs = blocks = samplers = offsets = dropped = 0
    failures = []
    for m in manifest["materials"]:
        units = {t["name"]: t["unit"] for t in m["textures"]}
        # The material block's binding point is its group, as `conventions.glsl.binding_model` says.
        block_slots = dict(slots, material=(m["uniform_block"] or {}).get("group"))
        layouts = {"frame": engine["structs"]["FrameUniforms"], "draw": engine["structs"]["DrawUniforms"],
                   "material": m["uniform_block"]}
        for v in m["variants"]:
            vs_i, fs_i = v["files"]["glsl"]
            label = f"{m['name']} {v['key']}"
            try:
                text = [open(os.path.join(lib, m["name"], m["files"][i])).read() for i in (vs_i, fs_i)]
                p = link(text[0], text[1], label)
                programs += 1
                names = m["gl_names"][v["gl_names"]]
                for stage in ("vertex", "fragment"):
                    for resource, gl_name in names[stage]["blocks"].items():
                        index = GL.glGetUniformBlockIndex(p, gl_name)
                        if index == GL.GL_INVALID_INDEX:
                            raise RuntimeError(f"{label}: block {gl_name} ({resource}) does not resolve")
                        binding = block_parameter(p, index, GL.GL_UNIFORM_BLOCK_BINDING)
                        if binding != block_slots[resource]:
                            raise RuntimeError(f"{label}: {gl_name} is at binding {binding}, the manifest says {block_slots[resource]}")
                        offsets += check_offsets(block_offsets(p, index), layouts[resource], f"{label} {gl_name}")
                        blocks += 1
                    for resource, gl_name in names[stage]["samplers"].items():
                        loc = GL.glGetUniformLocation(p, gl_name)
                        if loc < 0:
                            raise RuntimeError(f"{label}: sampler {gl_name} ({resource}) does not resolve")
                        unit = (GL.GLint * 1)()
                        GL.glGetUniformiv(p, loc, unit)
                        want = slots["environment"] if resource == "environment" else units[resource]
                        if unit[0] != want:
                            raise RuntimeError(f"{label}: {gl_name} is on unit {unit[0]}, the manifest says {want}")
                        samplers += 1
                for name in ("naga_vs_first_instance",):
                    if name in text[0] and GL.glGetUniformLocation(p, name) < 0:
                        if name not in droppable:
                            raise RuntimeError(f"{label}: {name} was dropped, and the manifest does not allow it")
                        dropped += 1
            except RuntimeError as e:
                failures.append(str(e))
    for f in failures[:10]:
        print(f, file=sys.stderr)
    print(f"{renderer}: {len(failures)} failures", file=sys.stderr)
    print(f"{programs} {blocks} {samplers} {offsets} {dropped}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
