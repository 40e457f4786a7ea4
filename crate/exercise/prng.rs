//! The exercises' own deterministic random numbers: SplitMix64 (Steele, Lea and Flood 2014) on
//! `u64` integer arithmetic only, so a seed gives the same problem natively and in WebAssembly.
//!
//! No floating point is involved in drawing: choices are `next_u64() % n`, and every number of a
//! problem comes from a table of "nice" values indexed by such a choice.

/// SplitMix64: `state += 0x9E3779B97F4A7C15`, then two xor-shift-multiply rounds.
///
/// Example: `Rng::new(0).next_u64()` is `0xE220A8397B1DCDAF` (the reference implementation's
/// first output for seed 0).
#[derive(Debug, Clone)]
pub struct Rng {
    state: u64,
}

impl Rng {
    /// A generator started at `seed`.
    pub fn new(seed: u64) -> Rng {
        Rng { state: seed }
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// A whole number in `0..n` (`n > 0`; `n = 0` gives 0).
    pub fn below(&mut self, n: usize) -> usize {
        if n == 0 {
            return 0;
        }
        (self.next_u64() % n as u64) as usize
    }

    /// One element of `items` (which must not be empty).
    pub fn pick<T: Copy>(&mut self, items: &[T]) -> T {
        items[self.below(items.len())]
    }

    /// `true` or `false`, each half the time.
    pub fn coin(&mut self) -> bool {
        self.next_u64() >> 63 == 1
    }

    /// A whole number in `lo..=hi`.
    pub fn int(&mut self, lo: i32, hi: i32) -> i32 {
        lo + self.below((hi - lo + 1).max(1) as usize) as i32
    }
}

/// FNV-1a (64 bit) of a student's name mixed with a course's seed: the seed of that student's
/// problems, so every student gets their own variants and the same ones on every visit.
///
/// Example: `student_seed("", 42)` is not 42 but is the same on every machine.
pub fn student_seed(student: &str, seed: u64) -> u64 {
    let mut h: u64 = 0xCBF2_9CE4_8422_2325;
    for b in student.bytes().chain(seed.to_le_bytes()) {
        h ^= b as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01B3);
    }
    // Seeds cross to JavaScript as numbers: keep them below 2^53.
    h & ((1u64 << 53) - 1)
}
