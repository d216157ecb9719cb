"""MaterialX's own checks on each .mtlx named: the document loads, validates against
MaterialX's standard libraries (OpenPBR Surface among them), and its material generates
GLSL and OSL source. Prints one line per file; exits 1 on the first failure.
Used by cli/tests/cli.rs (`weft export -o NAME.mtlx`)."""
import sys

import MaterialX as mx
from MaterialX import PyMaterialXGenShader as gen_shader
from MaterialX import PyMaterialXGenGlsl as gen_glsl
from MaterialX import PyMaterialXGenOsl as gen_osl


def check(path, stdlib, search):
    doc = mx.createDocument()
    mx.readFromXmlFile(doc, path)
    doc.setDataLibrary(stdlib)
    valid, message = doc.validate()
    if not valid:
        return f"does not validate: {message}"
    materials = doc.getMaterialNodes()
    if len(materials) != 1:
        return f"has {len(materials)} materials, expected 1"
    shaders = mx.getShaderNodes(materials[0])
    if len(shaders) != 1 or shaders[0].getCategory() != "open_pbr_surface":
        return "its material is not one open_pbr_surface"
    sizes = []
    for generator in (gen_glsl.GlslShaderGenerator.create(), gen_osl.OslShaderGenerator.create()):
        context = gen_shader.GenContext(generator)
        context.registerSourceCodeSearchPath(search)
        shader = generator.generate(materials[0].getName(), shaders[0], context)
        if shader is None:
            return f"{generator.getTarget()} generated nothing"
        stage = gen_shader.PIXEL_STAGE if generator.getTarget() != "genosl" else shader.getStage(0).getName()
        sizes.append(f"{generator.getTarget()} {len(shader.getSourceCode(stage))} chars")
    return "ok: " + ", ".join(sizes)


def main():
    search = mx.getDefaultDataSearchPath()
    stdlib = mx.createDocument()
    mx.loadLibraries(mx.getDefaultDataLibraryFolders(), search, stdlib)
    for path in sys.argv[1:]:
        result = check(path, stdlib, search)
        print(f"{path}: {result}")
        if not result.startswith("ok"):
            sys.exit(1)


if __name__ == "__main__":
    main()
