//! Test files for a student's own quaternion code, generated from the core's formulas.
//!
//! A student picks a language, a test framework and a convention (the library whose types and
//! layout the file speaks) and a seed; [`export_tests`] returns a file name and the text of a
//! test file whose cases ([`cases::cases`]) the core computed: the i/j/k table, products in
//! both orders, the inverse of a non-unit q, `RotationAxis` at 0, pi/2, pi and 2 pi, `R_q` or
//! its transpose, rotated vectors, slerp at t = 0, 0.25, 0.5, 1 with nearly equal and
//! opposite-sign pairs, and Euler angles in the convention's order. The top of every file is an
//! adapter the student edits to reach their own class; each failing case prints the formula it
//! checks. Pure Rust, no web types: `crate/bindings/export.rs` exposes it as `exportTests`.
//!
//! Targets ([`TARGETS`]): C++ (doctest, Catch2, GoogleTest) for the VGP334 course library (row
//! vectors) or GLM; C# with NUnit (`System.Numerics`) or the Unity Test Framework
//! (`UnityEngine`); HLSL and GLSL as a function that returns how many cases failed.

pub mod cases;
pub mod code;
mod cpp;
mod csharp;
mod shader;

use std::fmt;

/// How a convention builds a quaternion from Euler angles.
#[derive(Debug, Clone, PartialEq)]
pub struct EulerConvention {
    /// The function the file calls, for titles: `"Quaternion.Euler"`.
    pub function: &'static str,
    /// The glam order name ([`crate::euler::ORDER_NAMES`]) the function's rotation equals.
    pub order: &'static str,
    /// Which of the function's three arguments is glam's first, second and third angle.
    pub slots: [usize; 3],
    /// Arguments in degrees (else radians).
    pub degrees: bool,
    /// What the case checks, printed on failure.
    pub formula: &'static str,
}

/// The library a file speaks to: its layout and its Euler angles.
#[derive(Debug, Clone, PartialEq)]
pub struct Convention {
    /// The id `exportTests` takes: `"vgp334"`.
    pub id: &'static str,
    /// What it is, for the file's header.
    pub label: &'static str,
    /// Row vectors (`v' = v M`), so matrices are the transpose of the lecture's `R_q`.
    pub row_vectors: bool,
    /// The Euler constructor, if the convention has one the file tests.
    pub euler: Option<EulerConvention>,
}

/// One language and its frameworks and conventions, as `exportTargets()` lists them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Target {
    /// `"cpp"`, `"csharp"`, `"hlsl"`, `"glsl"`.
    pub language: &'static str,
    /// The frameworks of this language: `["doctest", "catch2", "gtest"]`.
    pub frameworks: &'static [&'static str],
    /// The conventions of this language: `["vgp334", "glm"]`.
    pub conventions: &'static [&'static str],
}

/// Every choice `exportTests` accepts.
pub const TARGETS: [Target; 4] = [
    Target {
        language: "cpp",
        frameworks: &["doctest", "catch2", "gtest"],
        conventions: &["vgp334", "glm"],
    },
    Target {
        language: "csharp",
        frameworks: &["nunit", "unity"],
        conventions: &["system-numerics", "unity"],
    },
    Target {
        language: "hlsl",
        frameworks: &["function"],
        conventions: &["vgp334"],
    },
    Target {
        language: "glsl",
        frameworks: &["function"],
        conventions: &["glm"],
    },
];

const XYZ_EX: &str = "Euler (x, y, z) in radians, applied x first, then y, then z about the fixed axes: q = q_z(z) q_y(y) q_x(x)";

/// The convention named `id`, with its layout and Euler order.
pub fn convention(id: &str) -> Option<Convention> {
    Some(match id {
        "vgp334" => Convention {
            id: "vgp334",
            label: "the VGP334 course library (row vectors v' = v M, so matrices are R_q transposed; radians; Quaternion(w, x, y, z))",
            row_vectors: true,
            euler: Some(EulerConvention {
                function: "Quaternion::RotationEuler",
                order: "XYZEx",
                slots: [0, 1, 2],
                degrees: false,
                formula: XYZ_EX,
            }),
        },
        "glm" => Convention {
            id: "glm",
            label: "GLM (column vectors v' = M v, column-major m[col][row]; radians; glm::quat(w, x, y, z) stores x, y, z, w)",
            row_vectors: false,
            euler: Some(EulerConvention {
                function: "glm::quat(glm::vec3",
                order: "XYZEx",
                slots: [0, 1, 2],
                degrees: false,
                formula: XYZ_EX,
            }),
        },
        "system-numerics" => Convention {
            id: "system-numerics",
            label: "System.Numerics (row vectors: Matrix4x4.CreateFromQuaternion is R_q transposed, M11..M44; radians; new Quaternion(x, y, z, w))",
            row_vectors: true,
            euler: Some(EulerConvention {
                function: "Quaternion.CreateFromYawPitchRoll",
                order: "YXZ",
                slots: [0, 1, 2],
                degrees: false,
                formula: "CreateFromYawPitchRoll(yaw, pitch, roll) in radians: roll about z first, then pitch about x, then yaw about y: q = q_y(yaw) q_x(pitch) q_z(roll)",
            }),
        },
        "unity" => Convention {
            id: "unity",
            label: "UnityEngine (column vectors: Matrix4x4.Rotate is R_q, m[row, col]; Quaternion.Euler in degrees; new Quaternion(x, y, z, w); left-handed axes, same component formulas)",
            row_vectors: false,
            euler: Some(EulerConvention {
                function: "Quaternion.Euler",
                order: "YXZ",
                slots: [1, 0, 2],
                degrees: true,
                formula: "Quaternion.Euler(x, y, z) in degrees: z about z first, then x about x, then y about y: q = q_y(y) q_x(x) q_z(z)",
            }),
        },
        _ => return None,
    })
}

/// A generated test file.
#[derive(Debug, Clone, PartialEq)]
pub struct ExportedFile {
    /// A file name for the download: `test_quaternion_vgp334_doctest_seed1.cpp`.
    pub filename: String,
    /// The whole file.
    pub text: String,
}

/// Why `exportTests` refused its choices.
#[derive(Debug, Clone, PartialEq)]
pub enum ExportError {
    /// `field` (`language`, `framework`, `convention`) is not one of `choices`.
    Unknown {
        field: &'static str,
        given: String,
        choices: String,
    },
    /// The seed is not an integer from 0 to 4294967295.
    BadSeed { given: String },
    /// The core refused an input (cannot happen for the built-in cases).
    Math(crate::MathError),
    /// A code view's function or target is unknown ([`code::code_view`]).
    UnknownCode { message: String },
}

impl fmt::Display for ExportError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ExportError::Unknown {
                field,
                given,
                choices,
            } => write!(
                f,
                "unknown {field} \"{given}\" for exportTests: use one of {choices} (exportTargets() lists every choice)"
            ),
            ExportError::BadSeed { given } => write!(
                f,
                "the seed {given} for exportTests must be an integer from 0 to 4294967295"
            ),
            ExportError::Math(e) => write!(f, "{e}"),
            ExportError::UnknownCode { message } => write!(f, "{message}"),
        }
    }
}

impl std::error::Error for ExportError {}

impl From<crate::MathError> for ExportError {
    fn from(e: crate::MathError) -> Self {
        ExportError::Math(e)
    }
}

fn quoted(names: &[&str]) -> String {
    names
        .iter()
        .map(|n| format!("\"{n}\""))
        .collect::<Vec<_>>()
        .join(", ")
}

fn unknown(field: &'static str, given: &str, choices: &[&str]) -> ExportError {
    ExportError::Unknown {
        field,
        given: given.chars().take(40).collect(),
        choices: quoted(choices),
    }
}

/// Checks a seed given as a number: an integer from 0 to 2^32 - 1.
pub fn seed(value: f64) -> Result<u32, ExportError> {
    if value.fract() == 0.0 && (0.0..=f64::from(u32::MAX)).contains(&value) {
        Ok(value as u32)
    } else {
        Err(ExportError::BadSeed {
            given: crate::decimal::display(value),
        })
    }
}

/// The test file for `language`, `framework`, `convention` and `seed`.
///
/// Errors: a choice that [`TARGETS`] does not list for that language gives
/// [`ExportError::Unknown`] naming it and the valid choices.
/// Example: `export_tests("cpp", "doctest", "vgp334", 1)` is
/// `test_quaternion_vgp334_doctest_seed1.cpp`, about 40 doctest cases.
pub fn export_tests(
    language: &str,
    framework: &str,
    convention_id: &str,
    seed: u32,
) -> Result<ExportedFile, ExportError> {
    let languages: Vec<&str> = TARGETS.iter().map(|t| t.language).collect();
    let target = TARGETS
        .iter()
        .find(|t| t.language == language)
        .ok_or_else(|| unknown("language", language, &languages))?;
    if !target.frameworks.contains(&framework) {
        return Err(unknown("framework", framework, target.frameworks));
    }
    if !target.conventions.contains(&convention_id) {
        return Err(unknown("convention", convention_id, target.conventions));
    }
    let convention = convention(convention_id)
        .ok_or_else(|| unknown("convention", convention_id, target.conventions))?;
    let cases = cases::cases(&convention, seed)?;
    let header = Header {
        language,
        framework,
        convention: &convention,
        seed,
    };
    let (extension, text) = match language {
        "cpp" => ("cpp", cpp::write(&header, &cases)),
        "csharp" => ("cs", csharp::write(&header, &cases)),
        "hlsl" => (
            "hlsl",
            shader::write(&header, &cases, shader::Dialect::Hlsl),
        ),
        _ => (
            "glsl",
            shader::write(&header, &cases, shader::Dialect::Glsl),
        ),
    };
    let stem = match language {
        "csharp" => format!(
            "QuaternionTests_{}_{}_Seed{seed}",
            camel(convention_id),
            camel(framework)
        ),
        _ => format!(
            "test_quaternion_{}_{framework}_seed{seed}",
            convention_id.replace('-', "_")
        ),
    };
    Ok(ExportedFile {
        filename: format!("{stem}.{extension}"),
        text,
    })
}

fn camel(id: &str) -> String {
    id.split('-')
        .map(|part| {
            let mut chars = part.chars();
            match chars.next() {
                Some(c) => c.to_ascii_uppercase().to_string() + chars.as_str(),
                None => String::new(),
            }
        })
        .collect()
}

/// What every writer prints at the top.
pub(crate) struct Header<'a> {
    pub language: &'a str,
    pub framework: &'a str,
    pub convention: &'a Convention,
    pub seed: u32,
}

impl Header<'_> {
    /// The lines that say what generated the file and how to regenerate it, without a comment
    /// marker.
    pub fn provenance(&self, cases: usize) -> Vec<String> {
        vec![
            "Quaternion Playground: tests for your own quaternion code, generated from the lecture's formulas.".into(),
            format!(
                "Target: {} / {} / {}, seed {}, {cases} cases.",
                self.language, self.framework, self.convention.id, self.seed
            ),
            format!("Convention: {}.", self.convention.label),
            format!(
                "Regenerate: exportTests({{ language: \"{}\", framework: \"{}\", convention: \"{}\", seed: {} }}) in the playground.",
                self.language, self.framework, self.convention.id, self.seed
            ),
            "Tolerances are per case, for 32-bit floats: the largest absolute difference per component.".into(),
        ]
    }
}

/// A number as a floating-point literal that round-trips: `0.5`, `-60.0`, `1e-6` (never `-0`).
pub(crate) fn literal(value: f64) -> String {
    let v = value + 0.0;
    let text = crate::decimal::debug(v);
    if text.contains('.') || text.contains('e') || text.contains("inf") || text.contains("NaN") {
        text
    } else {
        format!("{text}.0")
    }
}
