//! The arguments of `sweep`, `merge`, `check` and `plot`.

use super::*;

#[derive(Debug, Clone, Args)]
#[command(after_help = SWEEP_HELP)]
pub struct SweepArgs {
    /// Sweep file (JSON), or the name of a shipped sweep (`plate-impact sweeps` lists them); a
    /// path that exists wins over a shipped name.
    #[arg(default_value = DEFAULT_SWEEP, value_name = "FILE|NAME")]
    pub file: PathBuf,
    /// Worker threads (default: all cores).
    #[arg(long)]
    pub threads: Option<usize>,
    /// Output directory for <name>.json, <name>.svg, <name>.<field>.svg and <name>.csv.
    #[arg(long, default_value = "output")]
    pub out_dir: PathBuf,
    /// Refine every boundary along the second axis by bisection (tolerance from the file;
    /// default 0.005 m/s along V, a twentieth of the grid spacing along another axis).
    #[arg(long)]
    pub refine: bool,
    /// Continue an interrupted sweep from DIR/<name>.partial.jsonl, solving only missing cells.
    /// Without --resume or --fresh an existing checkpoint is refused (exit 2, left untouched).
    #[arg(long, conflicts_with = "fresh")]
    pub resume: bool,
    /// Discard an existing checkpoint DIR/<name>.partial.jsonl and start over.
    #[arg(long)]
    pub fresh: bool,
    /// Compute only shard K of N (cells with index % N == K - 1) into
    /// DIR/<name>.shard-K-of-N.json; combine the shards with `merge`. `auto` takes K and N
    /// from SLURM_ARRAY_TASK_ID, SLURM_ARRAY_TASK_COUNT and SLURM_ARRAY_TASK_MIN;
    /// `auto:ID/COUNT` from the environment variables ID and COUNT (K from 1);
    /// `auto0:ID/COUNT` with K from 0
    /// (HTCondor's $(Process)).
    #[arg(long, value_name = "K/N|auto|auto:ID/COUNT|auto0:ID/COUNT")]
    pub shard: Option<String>,
    /// No progress lines on stderr (errors and warnings still appear).
    #[arg(short, long)]
    pub quiet: bool,
    #[command(flatten)]
    pub figures: crate::cli::png::FigureArgs,
}

const SWEEP_HELP: &str = "\
Progress goes to stderr: a bar on a terminal, else a plain line at most every 10 % or 30 s.
SIGINT (Ctrl-C) or SIGTERM (Slurm's time limit) stops the sweep: the cells in flight finish,
the checkpoint is flushed, it says how many cells are saved, and the exit status is 130 or 143;
rerun with --resume. A second signal ends the program at once.

Examples:
  plate-impact sweep                                # shipped fig2a-rigid into output/
  plate-impact sweep fig2a-elastic --refine --out-dir maps
  plate-impact sweep my.json --shard auto --resume  # one task of a Slurm job array";

#[derive(Debug, Clone, Args)]
pub struct MergeArgs {
    /// Shard files DIR/<name>.shard-K-of-N.json, all N of them.
    #[arg(required = true)]
    pub shards: Vec<PathBuf>,
    /// Output directory for <name>.json and <name>.svg.
    #[arg(long, default_value = "output")]
    pub out_dir: PathBuf,
    /// Worker threads for the boundary refinement (default: all cores).
    #[arg(long)]
    pub threads: Option<usize>,
    /// Refine boundaries (as `sweep --refine`).
    #[arg(long)]
    pub refine: bool,
    /// No progress lines on stderr.
    #[arg(short, long)]
    pub quiet: bool,
}

#[derive(Debug, Clone, Args)]
pub struct CheckArgs {
    /// Sweep file with an `expect` list, or a shipped sweep's name.
    #[arg(value_name = "FILE|NAME")]
    pub file: PathBuf,
    /// Worker threads (default: all cores).
    #[arg(long)]
    pub threads: Option<usize>,
    /// No progress lines on stderr.
    #[arg(short, long)]
    pub quiet: bool,
}

#[derive(Debug, Clone, Args)]
pub struct PlotArgs {
    /// A sweep result, DIR/<name>.json; the maps are written beside it: DIR/<name>.svg (classes)
    /// and DIR/<name>.<field>.svg for each field map the sweep lists.
    pub file: PathBuf,
    /// Redraw only the map of this field (`termination` for the classes), with --log and
    /// --contour instead of the sweep file's settings.
    #[arg(long)]
    pub field: Option<String>,
    /// Colour the field on a log scale (with --field).
    #[arg(long)]
    pub log: bool,
    /// Contour lines at these values of the field, comma-separated (with --field).
    #[arg(long, value_name = "V1,V2,...", allow_hyphen_values = true)]
    pub contour: Option<String>,
    /// Label each region of the class map with its class.
    #[arg(long)]
    pub labels: bool,
    #[command(flatten)]
    pub figures: crate::cli::png::FigureArgs,
}
