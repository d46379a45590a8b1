//! `plate-impact compare A.json B.json [--svg OUT.svg]`: map B's classes against map A's, cell
//! by cell. Exit 0 if no cell changes class, 1 if some do, 2 if the maps are not comparable
//! (other axes or another grid) or cannot be read: a check that a change moved no boundary.

use super::check::read_result;
use super::error::CliError;
use super::png::{as_refs, FigureArgs};
use crate::io::{check_not_input, write_all_atomic};
use crate::plot::map::MapOptions;
use crate::sweep::compare::compare as compare_maps;
use clap::Args;
use std::path::{Path, PathBuf};

#[derive(Debug, Clone, Args)]
pub struct CompareArgs {
    /// Map A, a sweep result DIR/<name>.json: the map drawn.
    pub a: PathBuf,
    /// Map B, a sweep result of the same grid: its class boundaries drawn over A.
    pub b: PathBuf,
    /// Write the comparison figure here (A in colour, B's boundaries dashed, the cells whose
    /// class differs marked).
    #[arg(long, value_name = "OUT.svg")]
    pub svg: Option<PathBuf>,
    /// Label each region of A with its class.
    #[arg(long)]
    pub labels: bool,
    #[command(flatten)]
    pub figures: FigureArgs,
}

/// `plate-impact compare`.
pub fn compare(args: &CompareArgs) -> Result<i32, CliError> {
    args.figures.check()?;
    if args.svg.is_none() && args.figures.format != super::png::Format::Svg {
        return Err(CliError::Input(
            "--format png: writes a PNG beside the --svg figure; give --svg OUT.svg".into(),
        ));
    }
    let a = read_result(&args.a)?;
    let b = read_result(&args.b)?;
    let cmp = compare_maps(&a, &b).map_err(|e| CliError::Input(e.to_string()))?;
    if let Some(svg) = &args.svg {
        let paths: Vec<PathBuf> = std::iter::once(svg.clone())
            .chain(args.figures.png_paths(std::slice::from_ref(svg)))
            .collect();
        let refs: Vec<&Path> = paths.iter().map(|p| p.as_path()).collect();
        check_not_input(&args.a, &refs)?;
        check_not_input(&args.b, &refs)?;
        let opts = MapOptions {
            labels: args.labels,
        };
        let text = crate::plot::compare::compare_svg(&a, &b, &cmp, opts)?;
        let mut files = vec![(svg.clone(), text.into_bytes())];
        args.figures.add_pngs(&mut files)?;
        write_all_atomic(&as_refs(&files))?;
        for (p, _) in &files {
            say!("wrote {}", p.display());
        }
    }
    let names = [a.name.as_str(), b.name.as_str()];
    for line in cmp.summary(names) {
        say!("{line}");
    }
    Ok(if cmp.equal() { 0 } else { 1 })
}
