//! Prints an exported test file, as `exportTests` makes it in the page:
//! `cargo run --example export_tests -- cpp doctest vgp334 1 > test.cpp`.
//! tests/cpp/run.sh compiles and runs the result with g++.

use quaternion_playground::export::{export_tests, seed};

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [language, framework, convention, seed_text] = match <[String; 4]>::try_from(args) {
        Ok(a) => a,
        Err(_) => {
            eprintln!("usage: export_tests LANGUAGE FRAMEWORK CONVENTION SEED");
            std::process::exit(2);
        }
    };
    let result = seed_text
        .parse::<f64>()
        .map_err(|_| format!("the seed {seed_text} is not a number"))
        .and_then(|s| seed(s).map_err(|e| e.to_string()))
        .and_then(|s| {
            export_tests(&language, &framework, &convention, s).map_err(|e| e.to_string())
        });
    match result {
        Ok(file) => print!("{}", file.text),
        Err(message) => {
            eprintln!("export_tests: {message}");
            std::process::exit(1);
        }
    }
}
