//! Runs the calculator's parser and evaluator on arbitrary bytes (as UTF-8, lossily). Fails on
//! a panic (including a stack overflow), on an error range outside the source, and when a parsed
//! program, printed and parsed again, is not the same program.
#![no_main]

use libfuzzer_sys::fuzz_target;
use quaternion_playground::calculator;

fuzz_target!(|data: &[u8]| {
    let source = String::from_utf8_lossy(data);
    calculator::check_source(&source);
});
