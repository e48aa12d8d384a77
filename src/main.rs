//! `railvib`: the terminal UI when run without a subcommand, the headless
//! commands otherwise (see `railvib --help`).

fn main() -> std::process::ExitCode {
    railvib::cli::main()
}
