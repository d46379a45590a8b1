//! What the program says about itself: `sweeps` (the shipped sweep files), `completions SHELL`
//! (clap_complete) and `man [COMMAND] [--dir DIR]` (clap_mangen's sections, with EXAMPLES and
//! EXIT STATUS sections of our own in no-fill mode, so that each example keeps its line).

use super::error::CliError;
use super::{Cli, EXIT_STATUS};
use crate::sweep::{shipped, spec};
use clap::{Args, CommandFactory};
use roff::{roman, Roff};
use std::path::PathBuf;

/// `completions SHELL`.
#[derive(Debug, Clone, Args)]
pub struct CompletionsArgs {
    /// The shell to complete for.
    pub shell: clap_complete::Shell,
}

/// `man [COMMAND]`.
#[derive(Debug, Clone, Args)]
pub struct ManArgs {
    /// A subcommand's page (`plate-impact man sweep`); the main page without it.
    pub command: Option<String>,
    /// Write every page into DIR instead (plate-impact.1 and plate-impact-COMMAND.1 for each
    /// command), e.g. a directory on MANPATH such as ~/.local/share/man/man1.
    #[arg(long, value_name = "DIR", conflicts_with = "command")]
    pub dir: Option<PathBuf>,
}

/// `plate-impact sweeps`: name, grid and what each shipped sweep maps.
pub fn sweeps() -> Result<i32, CliError> {
    say!("shipped sweeps (run one with `plate-impact sweep NAME`; a file of that name wins):");
    for s in shipped::SHIPPED {
        let plan = spec::parse(s.text, s.name)?;
        let g = &plan.grid;
        say!(
            "  {:<16} {:>3} x {:<3} {:<24} {:<16} {}",
            s.name,
            g.x.len(),
            g.y.len(),
            format!("{} x {}", g.x.input, g.y.input),
            crate::report::ModelLabel(plan.template.modes).short(),
            s.about
        );
    }
    Ok(0)
}

/// `plate-impact completions SHELL`.
pub fn completions(args: &CompletionsArgs) -> Result<i32, CliError> {
    say!("{}", completion_script(args.shell));
    Ok(0)
}

/// The completion script of `shell`. clap_complete's bash script names the functions of a
/// hyphenated binary's subcommands `plate__subcmd__impact__subcmd__sweep` in its dispatch
/// table but `plate__impact__subcmd__sweep` where it sets `cmd`, so no subcommand ever
/// completed (a known clap_complete bug); the one spelling the dispatch should use is restored.
fn completion_script(shell: clap_complete::Shell) -> String {
    let mut cmd = Cli::command();
    let mut buf = Vec::new();
    clap_complete::generate(shell, &mut cmd, "plate-impact", &mut buf);
    let text = String::from_utf8_lossy(&buf).trim_end().to_string();
    match shell {
        clap_complete::Shell::Bash => text.replace("plate__subcmd__impact__", "plate__impact__"),
        _ => text,
    }
}

/// The examples of each manual page: what a user types, one command a line, with a comment.
fn examples(page: &str) -> &'static [&'static str] {
    match page {
        "run" => &[
            "plate-impact run                                   # the paper's case: 8.6 deg, 6 m/s, 7 modes",
            "plate-impact run --modes 2 --json rigid.json       # the rigid plate, the run JSON written",
            "plate-impact run --material steel --thickness-m 0.04 --csv steel.csv",
            "plate-impact run --separation brillouin-villat --plot figures",
        ],
        "sweep" => &[
            "plate-impact sweep                                 # shipped fig2a-rigid into output/",
            "plate-impact sweep fig2a-elastic --refine --out-dir maps",
            "plate-impact sweep my.json --shard auto --resume   # one task of a Slurm job array",
        ],
        "sweeps" => &["plate-impact sweeps                                # name, grid and model of each"],
        "check" => &[
            "plate-impact check ci-small                        # exit 0 if every expectation holds",
            "plate-impact check sweeps/fig2a-elastic.json",
        ],
        "plot" => &[
            "plate-impact plot output/fig2a-rigid.json          # redraw the class map",
            "plate-impact plot output/thickness-steel.json --field stress_to_yield --contour 1",
        ],
        "merge" => &[
            "plate-impact merge shards/fig2a-elastic.shard-*-of-16.json --out-dir output",
        ],
        "completions" => &[
            "plate-impact completions bash > ~/.local/share/bash-completion/completions/plate-impact",
            "plate-impact completions zsh > ~/.zfunc/_plate-impact",
            "plate-impact completions fish > ~/.config/fish/completions/plate-impact.fish",
        ],
        "man" => &[
            "plate-impact man | man -l -                        # this page",
            "plate-impact man sweep | man -l -                  # one command's page",
            "plate-impact man --dir ~/.local/share/man/man1     # every page, for `man plate-impact-run`",
        ],
        _ => &[
            "plate-impact run --alpha-deg 8.6 --v-m-s 6 --json paper.json",
            "plate-impact sweep                                 # shipped fig2a-rigid -> output/",
            "plate-impact sweep fig2a-elastic --refine --threads 2",
            "plate-impact sweep thickness-steel                 # a design map: thickness x V",
            "plate-impact sweeps                                # the shipped sweeps",
            "plate-impact man --dir DIR                         # one manual page per command",
        ],
    }
}

/// One manual page in roff: clap_mangen's title, name, synopsis, description, options and
/// subcommands; then NOTES (the prose of `--help` after the options, if any), EXAMPLES and EXIT
/// STATUS, in no-fill mode so that the lines stay as written.
fn page(cmd: clap::Command, name: &'static str, sub: Option<&str>) -> Result<String, CliError> {
    let notes = cmd
        .get_after_help()
        .map(|h| h.to_string())
        .and_then(|h| h.split("Examples:").next().map(|s| s.trim().to_string()))
        .filter(|s| !s.is_empty());
    let has_subcommands = cmd.get_subcommands().next().is_some();
    let man = clap_mangen::Man::new(cmd.name(name));
    let mut buf = Vec::new();
    let io = |e: std::io::Error| CliError::Io(format!("man: {e}"));
    man.render_title(&mut buf).map_err(io)?;
    man.render_name_section(&mut buf).map_err(io)?;
    man.render_synopsis_section(&mut buf).map_err(io)?;
    man.render_description_section(&mut buf).map_err(io)?;
    man.render_options_section(&mut buf).map_err(io)?;
    if has_subcommands {
        man.render_subcommands_section(&mut buf).map_err(io)?;
    }
    let mut roff = Roff::new();
    if let Some(notes) = notes {
        roff.control("SH", ["NOTES"]);
        for para in notes.split("\n\n") {
            roff.control("PP", [])
                .text([roman(para.replace('\n', " "))]);
        }
    }
    let mut literal = |title: &str, lines: &mut dyn Iterator<Item = &str>| {
        roff.control("SH", [title]).control("nf", []);
        for line in lines {
            roff.text([roman(line)]);
        }
        roff.control("fi", []);
    };
    literal("EXAMPLES", &mut examples(sub.unwrap_or("")).iter().copied());
    literal("EXIT STATUS", &mut EXIT_STATUS.lines().skip(1));
    let mut see = Roff::new();
    see.control("SH", ["SEE ALSO"]);
    see.text([roman(match sub {
        Some(_) => "plate-impact(1); docs/README.md in the source repository".to_string(),
        None => "docs/README.md in the source repository: the model, the data contract, batch \
                 runs and the measured figures"
            .to_string(),
    })]);
    Ok(format!(
        "{}{}{}",
        String::from_utf8_lossy(&buf),
        roff.to_roff(),
        see.to_roff()
    ))
}

/// The page of `plate-impact` (None) or of one of its subcommands, with its file name.
fn page_of(sub: Option<&str>) -> Result<(String, String), CliError> {
    let mut cmd = Cli::command().disable_help_subcommand(true);
    cmd.build();
    let Some(name) = sub else {
        return Ok(("plate-impact.1".into(), page(cmd, "plate-impact", None)?));
    };
    let names: Vec<&str> = cmd.get_subcommands().map(|c| c.get_name()).collect();
    let one = cmd.find_subcommand(name).cloned().ok_or_else(|| {
        CliError::Input(format!(
            "man {name}: no such command (one of {})",
            names.join(", ")
        ))
    })?;
    // A one-shot command: the page name lives as long as the process.
    let title: &'static str = format!("plate-impact-{name}").leak();
    Ok((format!("{title}.1"), page(one, title, Some(name))?))
}

/// `plate-impact man [COMMAND]` (the page on stdout), or `man --dir DIR` (every page into DIR:
/// plate-impact.1 and one plate-impact-COMMAND.1 per subcommand, as `man` finds them).
pub fn man(args: &ManArgs) -> Result<i32, CliError> {
    let Some(dir) = &args.dir else {
        say!("{}", page_of(args.command.as_deref())?.1.trim_end());
        return Ok(0);
    };
    let mut cmd = Cli::command().disable_help_subcommand(true);
    cmd.build();
    let mut subs: Vec<Option<String>> = vec![None];
    subs.extend(
        cmd.get_subcommands()
            .map(|c| Some(c.get_name().to_string())),
    );
    std::fs::create_dir_all(dir)
        .map_err(|e| CliError::Io(format!("{}: cannot create: {e}", dir.display())))?;
    for sub in subs {
        let (file, text) = page_of(sub.as_deref())?;
        let path = dir.join(file);
        crate::io::write_atomic(&path, text.as_bytes())
            .map_err(|e| CliError::Io(format!("{}: {e}", path.display())))?;
        tell!("wrote {}", path.display());
    }
    Ok(0)
}
