//! The `stickslip` binary: parse the command line, run, map errors to exit codes
//! (0 success, 1 user input error, 2 internal error).

use clap::Parser;

fn main() {
    let cli = stickslip::cli::Cli::parse();
    if let Err(e) = stickslip::cli::run(cli) {
        eprintln!("error: {e}");
        std::process::exit(e.exit_code());
    }
}
