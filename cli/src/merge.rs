//! `weft merge`: join the shards of one build into one library.

use crate::Failure;
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct MergeArgs {
    /// Where to write the library.
    pub out: PathBuf,
    /// The shard outputs.
    #[arg(required = true)]
    pub shards: Vec<PathBuf>,
}

pub fn run(args: MergeArgs) -> Result<(), Failure> {
    let summary = weft_compiler::merge::merge(&args.out, &args.shards).map_err(|d| Failure::from(vec![d]))?;
    println!("{summary}");
    Ok(())
}
