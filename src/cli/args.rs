//! The command line's arguments, as clap parses them.

use clap::{Parser, Subcommand, ValueEnum};

/// A compiler for robotic assembly programs.
///
/// A `.asm` file declares parts (CSG solids and STL meshes), a workcell
/// (table, robot arm, gripper, stock poses) and a program of assembly tasks
/// refined into elementary robot operations. `asmc` checks it, plans every
/// feasible assembly order, compiles it to joint trajectories, re-programs
/// the robot for any feasible order, draws it, and serves editors (`asmc
/// lsp`).
#[derive(Parser)]
#[command(name = "asmc", version, about, long_about)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
    /// Make warnings fail the command as errors do (`--deny warnings`), for CI.
    #[arg(long, value_enum, global = true, value_name = "WHAT")]
    pub deny: Option<Deny>,
}

#[derive(Clone, Copy, PartialEq, ValueEnum)]
pub enum Deny {
    /// Every warning (`asmc::W…`) is an error: exit 1, `"ok": false`.
    Warnings,
}

#[derive(Subcommand)]
pub enum Command {
    /// Check programs and report every problem found.
    ///
    /// Takes files and directories (every `.asm` file below, hidden
    /// directories and `target/` left out), checks each and, for more than
    /// one, sums them up at the end. Exits 0 when every file is clean, 1 when
    /// one has errors (or warnings, with `--deny warnings`).
    Check {
        /// The `.asm` files or directories, or `-` for standard input.
        #[arg(required = true, value_name = "FILE")]
        files: Vec<String>,
        /// How to print diagnostics.
        #[arg(long, value_enum, default_value_t = Format::Human)]
        format: Format,
    },
    /// Plan the assembly: precedence matrices, constraint graph, feasible sequences.
    ///
    /// Prints the intersection matrix IM and the precedence constraint matrix
    /// CM in the thesis' layout, the constraint graph's edges, the number of
    /// geometric checks and the exact number of feasible sequences.
    Plan {
        /// The `.asm` file, or `-` for standard input.
        file: String,
        /// How to print the plan.
        #[arg(long, value_enum, default_value_t = Format::Human)]
        format: Format,
        /// List the feasible sequences, `SeqNo : N Table => …`, in the order of
        /// the thesis' Appendix A (sequence 1 is the taught order).
        #[arg(long)]
        sequences: bool,
        /// With `--sequences`: print at most N.
        #[arg(long, value_name = "N", requires = "sequences")]
        limit: Option<u64>,
        /// With `--sequences`: start after the first K (no walk over them).
        #[arg(long, value_name = "K", requires = "sequences", default_value = "0")]
        skip: String,
        /// With `--sequences`: print them all, however many.
        #[arg(long, requires = "sequences", conflicts_with = "limit")]
        all: bool,
        /// Show the cells of IM and CM however many parts there are (by
        /// default only up to 40 parts; above, their size).
        #[arg(long)]
        matrices: bool,
        /// Draw the feasible assembly tree (cut after `--tree-nodes` nodes).
        #[arg(long)]
        tree: bool,
        /// The most nodes of the tree to draw (at most 100 000).
        #[arg(long, value_name = "N", default_value_t = 500, value_parser = clap::value_parser!(u32).range(1..=100_000))]
        tree_nodes: u32,
        /// Print a Graphviz DOT graph instead: the constraint graph or the assembly tree.
        #[arg(long, value_enum)]
        dot: Option<Dot>,
    },
    /// Compile a program to joint trajectories.
    ///
    /// Lowers every operation to Cartesian waypoints, solves the inverse
    /// kinematics, times the motion as fast as the joints' limits allow (joint
    /// moves synchronized rest to rest, straight lines and planned paths
    /// time-optimal along the path, `blend` via points rounded without a
    /// stop), checks it for collisions and samples it at `--rate`. Writes CSV,
    /// or the ROS program (a `trajectory_msgs/JointTrajectory` and the
    /// gripper's `control_msgs/GripperCommand` goals) as JSON, by the output's
    /// extension; prints the cycle time of each task and what it is spent on.
    Compile {
        /// The `.asm` file, or `-` for standard input.
        file: String,
        /// The output file: `.csv` or `.json` (written atomically).
        #[arg(short, long, value_name = "FILE")]
        output: Option<std::path::PathBuf>,
        /// The sampling rate, in samples per second.
        #[arg(long, value_name = "HZ", default_value_t = 100.0)]
        rate: f64,
        /// Add each joint's velocity and acceleration to the CSV.
        #[arg(long)]
        derivatives: bool,
        /// What to write: the sampled joint trajectory, or the motion steps
        /// (each operation's approach, descend, grasp, … as tool poses) that
        /// it is computed from.
        #[arg(long, value_enum, default_value = "trajectory")]
        emit: Emit,
        /// The form of the cycle report (and of `--emit steps`, and of the
        /// diagnostics): a table for people, or JSON on standard output (a
        /// trajectory then needs `-o`).
        #[arg(long, value_enum, default_value = "human")]
        format: Format,
    },
    /// Write every feasible alternative program, re-ordered, in the same language.
    ///
    /// One complete program per feasible sequence, in the order of the
    /// thesis' Appendix A (sequence 1 is the taught order), each checked and
    /// compiled, headed by its sequence number, its order and its cycle time;
    /// plus `index.txt`. The directory is written whole or not at all.
    Resequence {
        /// The taught `.asm` program, or `-` for standard input.
        file: String,
        /// The directory to write (replaced as a whole when complete).
        #[arg(short, long, value_name = "DIR", required_unless_present = "count")]
        output: Option<std::path::PathBuf>,
        /// Print only the exact number of feasible programs.
        #[arg(long)]
        count: bool,
        /// Write at most N programs.
        #[arg(long, value_name = "N")]
        limit: Option<u64>,
        /// Start after the first K sequences.
        #[arg(long, value_name = "K", default_value = "0")]
        skip: String,
        /// Write them all, however many.
        #[arg(long, conflicts_with = "limit")]
        all: bool,
        /// Write the K programs with the least cycle time.
        #[arg(long, value_name = "K", value_parser = clap::value_parser!(u32).range(1..), conflicts_with_all = ["order", "limit", "skip", "all"])]
        best: Option<u32>,
        /// Write the one program a rule chooses: `larger-first` (thesis §6.2.4).
        #[arg(long, value_enum, conflicts_with_all = ["limit", "skip", "all"])]
        order: Option<Rule>,
        /// How to report: for people, or the JSON envelope (the programs
        /// written, or the diagnostics) on standard output.
        #[arg(long, value_enum, default_value_t = Format::Human)]
        format: Format,
    },
    /// Solve a TSPLIB sequential ordering problem exactly.
    ///
    /// The optimiser of `resequence --best` on a public benchmark: the
    /// cheapest orders of the nodes (an asymmetric travelling salesman path
    /// under precedence constraints), by dynamic programming over the
    /// downsets. Prints each order's cost and its nodes (numbered from 1).
    Sop {
        /// The `.sop` file, or `-` for standard input.
        file: String,
        /// How many of the cheapest orders to print.
        #[arg(long, value_name = "K", default_value_t = 1, value_parser = clap::value_parser!(u32).range(1..=10_000))]
        best: u32,
    },
    /// Draw pictures of a program into a directory.
    ///
    /// Writes the constraint graph (`cg.dot`, `cg.svg`), the feasible assembly
    /// tree (`tree.dot`, `tree.svg`), the workcell seen from above with the
    /// overlapping footprints (`topview.svg`), each joint's motion against
    /// time (`joints.svg`) and the program as an animated 3D scene, glTF
    /// binary (`scene.glb`). The directory is written whole or not at all.
    Render {
        /// The `.asm` file, or `-` for standard input.
        file: String,
        /// The directory to write (replaced as a whole when complete).
        #[arg(short, long, value_name = "DIR")]
        output: std::path::PathBuf,
        /// How to report: for people, or the JSON envelope (the files written,
        /// or the diagnostics) on standard output.
        #[arg(long, value_enum, default_value_t = Format::Human)]
        format: Format,
    },
    /// Serve the Language Server Protocol on standard input and output.
    ///
    /// For editors: diagnostics as you type (the checker's at once, the
    /// planner's and the compiler's from the background), formatting, hover,
    /// go to definition, references, rename, completion and the outline.
    /// `editors/vscode/` is a client.
    Lsp,
    /// Print a shell's completion script for `asmc` on standard output.
    Completions {
        /// The shell.
        #[arg(value_enum)]
        shell: clap_complete::Shell,
    },
    /// Print the manual page of `asmc` (roff) on standard output.
    Man,
    /// Print a program in canonical form.
    ///
    /// Without options, prints the canonical form on standard output.
    Fmt {
        /// The `.asm` file, or `-` for standard input; with `--check` or
        /// `--write`, any number of files and directories.
        #[arg(required = true, value_name = "FILE")]
        files: Vec<String>,
        /// Exit 1 if a file is not in canonical form, naming it; the files
        /// that are not, counted at the end.
        #[arg(long, conflicts_with = "write")]
        check: bool,
        /// Rewrite the file in place (atomically).
        #[arg(long)]
        write: bool,
    },
}

#[derive(Clone, Copy, PartialEq, ValueEnum)]
pub enum Rule {
    /// Larger parts first (by volume), ties by the taught order.
    LargerFirst,
}

#[derive(Clone, Copy, PartialEq, ValueEnum)]
pub enum Dot {
    /// The constraint graph CG.
    Graph,
    /// The feasible assembly tree.
    Tree,
}

#[derive(Clone, Copy, PartialEq, ValueEnum)]
pub enum Emit {
    /// The joint trajectory, sampled (CSV, or ROS JSON for `-o FILE.json`).
    Trajectory,
    /// The motion steps, before any joint value.
    Steps,
}

#[derive(Clone, Copy, PartialEq, ValueEnum)]
pub enum Format {
    /// For people: the command's text or tables, and diagnostics drawn
    /// against the source on standard error.
    Human,
    /// For tools: one JSON document on standard output, the same envelope for
    /// every command (`{"version": 1, "command": …, "ok": …, "diagnostics":
    /// […], …}`, docs/json.md).
    Json,
}
