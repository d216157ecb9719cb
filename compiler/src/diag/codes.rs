//! Stable diagnostic codes. Every [`Diagnostic`](super::Diagnostic) carries one; tools match on
//! the code, never on the message text, which may be reworded. A code, once published, keeps
//! its meaning: a retired code is never reused. `docs/diagnostics.md` lists every code with an
//! example and its fix; it is generated from this table and the `tests/fail` goldens.
//!
//! Numbering by the stage that finds the problem: `E00xx` reading files and TOML, `E01xx` the
//! material description, `E02xx` shading-code syntax and size limits, `E03xx` names and
//! declarations, `E04xx` types and calls, `E05xx` statements and control flow, `E06xx`
//! variants, `E07xx` builds and output directories, `E08xx` target compilers, `E09xx` the
//! command line, `E0999` bugs in weft.

macro_rules! codes {
    ($( $name:ident = $id:literal, $title:literal, fix: $fix:literal; )*) => {
        /// A stable diagnostic code (see the module documentation).
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
        pub enum Code {
            $(
                #[doc = $title]
                $name,
            )*
        }

        impl Code {
            /// Every code, in numeric order.
            pub const ALL: &'static [Code] = &[$(Code::$name),*];

            /// The code as printed: `E0401`.
            pub fn id(self) -> &'static str {
                match self { $(Code::$name => $id),* }
            }

            /// What the code means, in a few words.
            pub fn title(self) -> &'static str {
                match self { $(Code::$name => $title),* }
            }

            /// How to fix the problem, in a sentence or two.
            pub fn fix(self) -> &'static str {
                match self { $(Code::$name => $fix),* }
            }
        }
    };
}

codes! {
    // Reading files and TOML.
    FileUnreadable = "E0001", "a file or directory cannot be read",
        fix: "Check that the path exists and is readable; the message carries the system's reason.";
    NotAFile = "E0002", "the path is not a regular file",
        fix: "Point weft at a regular file. FIFOs, devices, directories and dangling or looping symbolic links are refused before they are opened, so nothing blocks.";
    FileTooLarge = "E0003", "a file is larger than weft reads",
        fix: "Material files are limited to 1 MB and usage lists to 64 MB; split the material or move data into textures.";
    NotUtf8 = "E0004", "a material file is not UTF-8 text",
        fix: "Save the file as UTF-8; the caret marks the first byte that is not.";
    TomlSyntax = "E0005", "TOML syntax error",
        fix: "Fix the TOML at the caret (an unclosed string or table header, a missing `=`, ...).";
    UnknownKey = "E0006", "unknown key in a material file",
        fix: "Remove the key or correct its spelling; the label names the keys allowed there.";
    MissingKey = "E0007", "a required key is missing",
        fix: "Add the key the message names (every material needs `[material] name`).";
    WrongTomlType = "E0008", "a key holds the wrong type of TOML value",
        fix: "Write the value with the type the schema expects (a string, a number, an array, a table).";
    DuplicateKey = "E0009", "a TOML key is given twice",
        fix: "Remove one of the two definitions.";

    // The material description.
    InvalidName = "E0101", "a name is not an identifier",
        fix: "Names of materials, params, textures and features are ASCII letters, digits and `_`, at most 64, not starting with a digit.";
    ExtendsNotFound = "E0102", "the material named by `extends` is not found",
        fix: "Give the parent's path relative to this file, or `weft:standard` for the built-in Standard.";
    ExtendsCycle = "E0103", "an `extends` chain returns to a material it already passed",
        fix: "Break the cycle: a material cannot extend itself or one of its descendants.";
    ExtendsTooDeep = "E0104", "an `extends` chain is too deep",
        fix: "Flatten the chain; it is limited to 16 levels.";
    ParamTextureClash = "E0105", "a name is both a parameter and a texture",
        fix: "Rename one of the two; params and textures share one namespace in shading code.";
    CodeNotLiteral = "E0106", "shading code is in a basic string",
        fix: "Write code between `'''` and `'''` (a literal string): escapes in basic strings would make positions in the code unmappable.";
    DuplicatePass = "E0107", "a pass is declared twice",
        fix: "Give each `[[passes]]` entry its own name.";
    InvalidRenderState = "E0108", "invalid render state",
        fix: "Use a value the label lists: cull `back`/`front`/`none`, a named queue or 0..=5000, a named blend mode or `{ src, dst, op }`, an instance count 1..=256.";
    UnknownParamType = "E0110", "unknown parameter type",
        fix: "Use one of f32, vec2, vec3, vec4, color, i32, u32, bool.";
    ParamTypeChanged = "E0111", "a parameter inherited from the parent changes its type",
        fix: "Keep the parent's type (a child may change default, range, label and doc), or choose a new name.";
    ParamWithoutType = "E0112", "a parameter has no type",
        fix: "Add `type = \"f32\"` (or another parameter type).";
    InvalidRange = "E0113", "a parameter's range is invalid",
        fix: "Write `range = [min, max]` with min <= max; bool parameters have no range.";
    DefaultOutOfRange = "E0114", "a default lies outside the parameter's range",
        fix: "Move the default into the range, or widen the range.";
    WrongParamValue = "E0115", "a parameter value has the wrong shape or does not fit its type",
        fix: "Write a value of the parameter's type: a number for f32, `[x, y, z]` for vec3, an integer that fits for i32/u32, finite floats.";
    FeatureValuesInherited = "E0120", "an inherited feature changes its values",
        fix: "Remove `values` from the child (it may change default, mode, label and doc), or declare a new feature.";
    InvalidFeatureValues = "E0121", "a feature's values are invalid",
        fix: "Give 2 to 64 distinct identifier strings, or `[false, true]` for a toggle.";
    FeatureDefaultUnknown = "E0122", "a feature's default is not one of its values",
        fix: "Set `default` to one of the feature's `values`.";
    UnknownFeatureMode = "E0123", "unknown feature mode",
        fix: "Use `static` (one shader variant per value) or `dynamic` (one branch on a uniform).";
    UnknownFeature = "E0124", "unknown feature",
        fix: "Declare the feature under `[features]`, or correct its name.";
    UnknownFeatureValue = "E0125", "a feature has no such value",
        fix: "Use one of the values the feature declares.";
    FeatureNeedsValue = "E0126", "a feature is named without a value",
        fix: "Write `feature=value` (a toggle also accepts its name alone for `on`).";
    InvalidTexture = "E0130", "invalid texture description",
        fix: "Use dimension `2d` or `cube`, colour space `srgb` or `linear`, fallback `white`, `black`, `grey` or `normal`, and a name that is not an engine resource's (`frame`, `environment`, `environment_sampler`, `material`, `draw`).";
    TextureColourSpaceMissing = "E0131", "a texture does not say its colour space",
        fix: "Add `color = \"srgb\"` for colour maps or `color = \"linear\"` for data; an engine must know whether to decode sRGB.";
    InvalidInterchange = "E0140", "an interchange row is invalid",
        fix: "Give each `[[gltf]]` or `[[openpbr]]` row a `field` and one of `param`, `expr`, `value`, `feature`, `texture` or `note`, with the keys that kind takes and values of the field's type (docs/manifest.md, \"Interchange\").";
    UnknownInterchangeField = "E0141", "an interchange row names a glTF field or OpenPBR input weft does not know",
        fix: "Name a glTF material field by its JSON path (`pbrMetallicRoughness.roughnessFactor`, `extensions.KHR_materials_sheen.sheenColorFactor`) or an OpenPBR Surface input (`fuzz_color`); `weft show interchange` lists them.";
    UnknownInterchangeName = "E0142", "an interchange row names a param or texture the material lacks",
        fix: "Name one of the material's params or textures (its own or inherited), or declare it.";

    // Shading-code syntax and size limits.
    SyntaxError = "E0201", "syntax error in shading code",
        fix: "Fix the code at the caret; the label says what the grammar expected there.";
    NameTooLong = "E0202", "a name is too long",
        fix: "Shorten the name to at most 128 characters; GLSL compilers refuse long names.";
    NestedTooDeep = "E0203", "code is nested too deeply",
        fix: "Split deep nesting (brackets, types, blocks, structs, operators) into `let`s, functions or flatter data.";
    TooLong = "E0204", "a construct is too long",
        fix: "Split a long operand chain with `let`, or a long `else if` chain into a lookup in a `const` array.";
    InvalidCharacter = "E0205", "a character is not allowed in shading code",
        fix: "Names and operators are ASCII; non-ASCII text and control characters may appear only in comments.";
    UnterminatedComment = "E0206", "a block comment is not closed",
        fix: "Close the `/*` with `*/`.";
    LiteralOutOfRange = "E0207", "a literal does not fit its type",
        fix: "Use a value inside the type's range (f32, or 32-bit integers).";
    NotCallable = "E0208", "something other than a function name is called",
        fix: "Call functions by name; methods are written as functions, `to_world(s, v)`.";

    // Names and declarations.
    UnknownName = "E0301", "unknown name",
        fix: "Declare the local, param, texture or constant, or correct the name.";
    UnknownFunction = "E0302", "unknown function",
        fix: "Define the function or correct its name (a builtin, a function of the material or its parents, or a type constructor).";
    UnknownType = "E0303", "an unknown or unsupported type",
        fix: "Use a built-in type (f32, i32, u32, bool, vecN, mat3x3, mat4x4) or a declared struct; arrays are `array<T, N>` with 1 <= N <= 1024 and hold no arrays (GLSL ES 3.00 cannot declare them).";
    UnknownField = "E0304", "the value has no such field",
        fix: "Use a field the struct declares, or a swizzle on a vector.";
    DefinedTwice = "E0305", "a name is defined twice in one scope",
        fix: "Rename or remove one of the two definitions.";
    ReservedName = "E0306", "a built-in name is redefined",
        fix: "Choose a name that is not a built-in type or function.";
    InvalidStruct = "E0307", "a struct is invalid",
        fix: "Give the struct at least one field, and no texture fields.";
    NotConstant = "E0308", "a constant is needed",
        fix: "Use a literal or a `const` of scalar type here.";
    TextureArgument = "E0309", "a texture is passed to a function",
        fix: "Sample the texture in the caller and pass the value.";
    HookSignature = "E0310", "a hook or an overriding function has the wrong signature",
        fix: "Write the signature the label shows (the inherited one).";
    MissingStageFunction = "E0311", "a material has no stage function",
        fix: "Extend `weft:standard`, or define `vertex_main` and `fragment_main` in `[code]`.";
    UnknownVertexInput = "E0312", "the engine provides no such vertex input",
        fix: "Use one of the vertex attributes the engine interface provides (docs/manifest.md).";
    VertexInputType = "E0313", "a vertex input has the wrong type",
        fix: "Declare the vertex input with the type the engine provides.";
    ModuleNotFound = "E0314", "an imported module is not found",
        fix: "`import weft::NAME` names a module weft ships (`weft show weft:modules` lists them); any other path is a `.weft` file relative to the importing file, `super` for its parent folder: `import lobes::{rim};` reads `lobes.weft` beside it.";
    ImportCycle = "E0315", "modules import each other in a cycle",
        fix: "Move what both modules need into a third module that both import.";
    UnknownImport = "E0316", "an imported name is not in the module",
        fix: "Import a function, struct or constant the module defines (the note lists them), or correct the spelling.";
    ModuleContent = "E0317", "a module holds what only a material may",
        fix: "A module holds functions, structs and constants of its own. Hooks, stage functions, params, textures and feature tests belong to a material: pass the values a module function needs as arguments.";
    UnknownModule = "E0318", "a qualified name's module is not imported",
        fix: "Import the module first (`import weft::sheen;` makes `sheen::NAME` available), or import the name itself.";

    // Types and calls.
    TypeMismatch = "E0401", "mismatched types",
        fix: "Convert the value (`f32(x)`, `vec3(x)`) or change the declaration; the label says which type was expected.";
    InvalidOperands = "E0402", "an operator does not apply to these operand types",
        fix: "Convert an operand; arithmetic needs matching scalar or vector types.";
    WrongArgumentCount = "E0403", "wrong number of arguments",
        fix: "Pass as many arguments as the function takes.";
    InvalidCall = "E0404", "invalid call",
        fix: "Pass arguments the function accepts; the label says which one is wrong.";
    InvalidConstructor = "E0405", "a value cannot be constructed from these arguments",
        fix: "Pass one scalar, or components that add up to the type's size.";
    InvalidSwizzle = "E0406", "invalid swizzle",
        fix: "Use up to four of `xyzw` (or `rgba`) within the vector's size, without mixing the sets.";
    InvalidIndex = "E0407", "invalid indexing",
        fix: "Index arrays, vectors and matrices with an integer inside their bounds.";
    InvalidIfExpression = "E0408", "invalid `if` expression",
        fix: "Both branches of an `if` expression give the same scalar or vector type.";
    InvalidFeatureTest = "E0409", "invalid feature test",
        fix: "Test a toggle as `feature.f`, and a multi-valued feature as `feature.f == value`.";
    NoValue = "E0410", "a call that returns nothing is used as a value",
        fix: "Call it as a statement, or make the function return a value.";

    // Statements and control flow.
    MissingReturn = "E0501", "a value is not returned",
        fix: "Return a value on every path of a function with a return type.";
    UnexpectedReturnValue = "E0502", "a value is returned from a function that returns nothing",
        fix: "Remove the value, or declare a return type.";
    BreakOutsideLoop = "E0503", "`break` or `continue` outside a loop",
        fix: "Use them inside a `for` loop only.";
    InvalidAssignment = "E0504", "invalid assignment",
        fix: "Assign to a `var` or a field of one; `let` bindings and parameters cannot change (copy into a `var`).";
    UselessExpression = "E0505", "an expression statement does nothing",
        fix: "Assign the value or remove the statement.";
    VarNeedsType = "E0506", "a `var` has neither a type nor a value",
        fix: "Write `var x: f32;` or `var x = 0.0;`.";
    LoopTooLong = "E0507", "a `for` loop is too long",
        fix: "Loops run at most 4096 times; shorten the bounds.";
    Recursion = "E0508", "recursion",
        fix: "Shaders cannot recurse; rewrite it as a bounded `for` loop.";
    NonUniformControlFlow = "E0509", "an operation needs uniform control flow",
        fix: "Move implicit-derivative sampling (`sample`, `dpdx`, ...) out of branches that depend on per-pixel values, or use `sample_level`.";
    NotInVertexStage = "E0510", "an operation is not allowed in the vertex stage",
        fix: "Use `sample_level` in the vertex stage; derivatives and `discard` belong to the fragment stage.";
    ConstantEvaluation = "E0511", "a constant expression cannot be evaluated",
        fix: "Change the expression so that its constant value exists and fits its type (no division by zero, overflow or NaN).";

    // Variants.
    VariantBudget = "E0601", "a material has more static variants than the budget",
        fix: "Restrict `[variants] build`, make features dynamic, or raise `--max-variants`.";
    DynamicFeatureInPattern = "E0602", "a variant pattern names a dynamic feature",
        fix: "Remove it: dynamic features are uniforms, not part of variant keys.";
    FilterSelectsNothing = "E0603", "a variant filter selects no variant",
        fix: "Loosen `[variants] build` or `forbid`, so that at least one allowed variant remains.";
    NotAVariantKey = "E0604", "text is not a variant key of the material",
        fix: "Write `feature=value` pairs, separated by commas, of the material's static features.";
    InvalidUsageList = "E0605", "a file is not a usage list this weft reads",
        fix: "Record the list with weft-runtime's `Library::write_usage` (docs/usage.md).";
    UnknownMaterial = "E0606", "a material is named that the build does not hold",
        fix: "Correct the name or add the material to the build.";
    RedundantFeatureValue = "E0607", "two values of a static feature give the same shaders (a warning)",
        fix: "The variants are duplicates: exclude the combination (`excludes` in `[features.NAME]`) or make the value change the program; a texture it binds does nothing there.";
    DeadTextureSample = "E0608", "a texture is sampled into a value nothing reads (a warning)",
        fix: "Use the value, or sample the texture only where it is read: the variant binds a texture that does nothing, and drivers drop its sampler.";
    UnseenSurfaceWrite = "E0609", "a hook writes a Surface field its default variant never reads (a warning)",
        fix: "Choose the feature value the note names (an alpha needs an alpha mode that blends or tests it; an emission needs `emission` on), or remove the write.";
    UnreadParam = "E0610", "a param is read by no built variant (a warning)",
        fix: "Read the param in a hook (in the variants it belongs to), or remove it: setting it changes nothing.";

    // Builds and output directories.
    NoMaterials = "E0701", "nothing to build",
        fix: "Give a directory holding `*.toml` material files.";
    DuplicateMaterialName = "E0702", "two materials have the same name",
        fix: "Rename one; a library holds each material name once.";
    InvalidOutputDirectory = "E0703", "the output directory cannot be used",
        fix: "Choose an output directory that is not a source folder, not a symbolic link, and empty or a weft library.";
    WriteFailed = "E0704", "an output cannot be written",
        fix: "Check the disk and permissions; the last good output is left as it was.";
    InvalidLibrary = "E0705", "a directory is not a weft library this weft reads",
        fix: "Build it with this weft (`weft build`); the message says what is missing or which format it has.";
    MergeMismatch = "E0706", "shard outputs do not belong to one build",
        fix: "Merge all N shards of one `weft build --shard I/N` run, built with the same options.";
    NotInLibrary = "E0707", "the library does not hold what was asked for",
        fix: "Ask for a material, variant, target or stage the library lists (`weft info`).";

    // Target compilers.
    NagaRejected = "E0801", "naga rejected a generated module",
        fix: "The note gives naga's reason; it points at shading code the checker accepted but a target cannot express (for example an unsupported stage input type).";
    TargetToolFailed = "E0802", "an external target tool failed",
        fix: "Install the tool the message names (SPIRV-Cross for `hlsl-direct`, SPIRV-Tools for `--optimize`), or drop the option.";

    // The command line.
    CommandLine = "E0901", "invalid command-line input",
        fix: "Run `weft help` for the command's arguments.";
    RenderFailed = "E0902", "rendering failed",
        fix: "The message gives the runtime's reason (no Vulkan device, a missing file, an unknown param).";

    // Bugs.
    Internal = "E0999", "internal compiler error",
        fix: "A bug in weft or naga, not in the input: please report it with the material that triggers it.";
}
