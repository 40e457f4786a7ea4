//! The calculator's built-in functions: names, argument counts, and what each argument is.

/// A built-in function.
#[derive(Debug)]
pub struct Function {
    pub name: &'static str,
    pub arity: usize,
    /// The arguments as a student would write them, e.g. `"q, t"`.
    pub parameters: &'static str,
    /// What it computes, for the README and the scene's help.
    pub meaning: &'static str,
}

const fn f(
    name: &'static str,
    arity: usize,
    parameters: &'static str,
    meaning: &'static str,
) -> Function {
    Function {
        name,
        arity,
        parameters,
        meaning,
    }
}

/// Every function, in the order the help lists them.
pub const FUNCTIONS: &[Function] = &[
    f("conj", 1, "q", "the conjugate q* = (w, -x, -y, -z)"),
    f("norm", 1, "q", "the norm |q| = sqrt(w^2 + x^2 + y^2 + z^2)"),
    f("inv", 1, "q", "the inverse q^-1 = q* / |q|^2"),
    f("normalize", 1, "q", "the unit quaternion q / |q|"),
    f(
        "dot",
        2,
        "p, q",
        "the dot product p0q0 + p1q1 + p2q2 + p3q3",
    ),
    f("exp", 1, "q", "the exponential e^w (cos|v|, v/|v| sin|v|)"),
    f("log", 1, "q", "the logarithm (ln|q|, v/|v| acos(w/|q|))"),
    f("pow", 2, "q, t", "the power q^t = exp(t log q), t real"),
    f("sqrt", 1, "q", "the square root q^(1/2)"),
    f("cos", 1, "x", "the cosine of a real angle x in radians"),
    f("sin", 1, "x", "the sine of a real angle x in radians"),
    f("tan", 1, "x", "the tangent of a real angle x in radians"),
    f(
        "acos",
        1,
        "x",
        "the arc cosine of x in [-1, 1], in radians in [0, pi]",
    ),
    f(
        "asin",
        1,
        "x",
        "the arc sine of x in [-1, 1], in radians in [-pi/2, pi/2]",
    ),
    f(
        "atan",
        1,
        "x",
        "the arc tangent of x, in radians in (-pi/2, pi/2)",
    ),
    f("re", 1, "q", "the real (scalar) part w"),
    f("scalar", 1, "q", "the real (scalar) part w"),
    f("vec", 1, "q", "the vector part (x, y, z)"),
    f("axis", 1, "q", "the unit rotation axis of q"),
    f(
        "angle",
        1,
        "q",
        "the rotation angle of q in radians, in [0, pi]",
    ),
    f(
        "arg",
        1,
        "z",
        "the argument atan2(b, a) of a complex number a + bi, in radians",
    ),
    f(
        "rot",
        4,
        "axis x, axis y, axis z, angle",
        "the rotation quaternion (cos(angle/2), axis sin(angle/2)); angle in radians",
    ),
    f("rotate", 4, "q, x, y, z", "the vector q (x, y, z) q^-1"),
    f(
        "slerp",
        3,
        "p, q, t",
        "spherical linear interpolation from p to q, the shorter way",
    ),
    f(
        "deg",
        1,
        "angle",
        "an angle in radians expressed in degrees: deg(pi) = 180",
    ),
    f(
        "rad",
        1,
        "angle",
        "an angle in degrees expressed in radians: rad(180) = pi",
    ),
];

/// The function called `name`, if there is one.
pub fn function(name: &str) -> Option<&'static Function> {
    FUNCTIONS.iter().find(|f| f.name == name)
}
