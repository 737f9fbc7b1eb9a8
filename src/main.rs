//! The `stickslip` binary: parse the command line, run, map errors to exit codes
//! (0 success, 1 user input error — a bad command line included, 2 internal error).

use clap::Parser;

fn main() {
    let cli = match stickslip::cli::Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            let code = if e.use_stderr() { 1 } else { 0 };
            let _ = e.print();
            std::process::exit(code);
        }
    };
    if let Err(e) = stickslip::cli::run(cli) {
        eprintln!("error: {e}");
        std::process::exit(e.exit_code());
    }
}
