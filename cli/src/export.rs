//! `weft export`: a material and its values as a binary glTF (`.glb`: its closest form in
//! core glTF and KHR extensions, with the exact weft entry beside it) or as a MaterialX
//! document with an OpenPBR Surface (`.mtlx`). README, "Take your material elsewhere". No GPU
//! is opened.

use crate::render::{load_material, runtime, same_file, user, MaterialChoice, MaterialValues};
use crate::Failure;
use std::path::PathBuf;
use weft_runtime::gltf_material::{export_material, glb};
use weft_runtime::Mesh;

#[derive(clap::Args)]
pub struct ExportArgs {
    /// A material .toml (compiled in memory) or a material name in --lib.
    pub material: String,
    #[command(flatten)]
    pub values: MaterialValues,
    /// The mesh the material is written on: sphere | plane | cube | cloth | FILE.gltf | FILE.glb
    #[arg(long, default_value = "sphere")]
    pub mesh: String,
    /// The file to write (atomically): `.glb` (binary glTF) or `.mtlx` (MaterialX, OpenPBR).
    #[arg(short, long)]
    pub out: PathBuf,
}

pub fn run(args: ExportArgs) -> Result<(), Failure> {
    let ext = args.out.extension().map(|e| e.to_string_lossy().to_ascii_lowercase()).unwrap_or_default();
    if ext != "glb" && ext != "mtlx" {
        return Err(user(format!(
            "`{}`: weft export writes binary glTF (`.glb`) or MaterialX with OpenPBR (`.mtlx`); name the file with one of them",
            args.out.display()
        )));
    }
    for (what, input) in [("the material", &args.material), ("the mesh", &args.mesh)] {
        if same_file(&PathBuf::from(input), &args.out) {
            return Err(user(format!("`-o {}` is {what}: write the glTF somewhere else", args.out.display())));
        }
    }
    weft_runtime::files::check_writable(&args.out).map_err(runtime)?;
    let mesh = Mesh::from_spec(&args.mesh).map_err(runtime)?;
    let choice = MaterialChoice {
        material: &args.material,
        lib: args.values.lib.clone(),
        set: &args.values.set,
        feature: &args.values.feature,
        texture: &[],
        backdrop: false,
    };
    let (loaded, m) = load_material(&choice, None)?;
    if ext == "mtlx" {
        let pbr = weft_runtime::openpbr::openpbr(&m);
        for w in &pbr.warnings {
            eprintln!("weft: note: not in OpenPBR: {w}");
        }
        let text = weft_runtime::openpbr::mtlx_document(&loaded.name, &m.variant_key(), &pbr);
        weft_runtime::files::write_atomic(&args.out, text.as_bytes()).map_err(runtime)?;
        println!(
            "weft: exported `{}` ({}) as MaterialX, an OpenPBR Surface with {} inputs -> {}",
            loaded.name,
            m.variant_key(),
            pbr.inputs.len(),
            args.out.display()
        );
        return Ok(());
    }
    let exported = export_material(&m).map_err(runtime)?;
    for w in &exported.warnings {
        eprintln!(
            "weft: note: {w} (the {} entry carries it for a weft reader)",
            weft_runtime::gltf_material::WEFT_EXTENSION
        );
    }
    weft_runtime::files::write_atomic(&args.out, &glb(&mesh, &exported)).map_err(runtime)?;
    println!(
        "weft: exported `{}` ({}) as glTF with {} -> {}",
        loaded.name,
        m.variant_key(),
        exported.extensions.join(", "),
        args.out.display()
    );
    Ok(())
}
