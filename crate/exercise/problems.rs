//! The eight problem types: each draws its numbers from tables of nice values, computes the model
//! answer and the wrong answers of the known misconceptions with the core's own formulas, and
//! writes the statement, hints and worked solution.

use glam::{DQuat, DVec3};

use super::nice::{self, Angle};
use super::prng::Rng;
use super::{settle, Answer, Exercise, Given, Hint, Misconception, ProblemType, Work};
use crate::calculator::Value;
use crate::euler::{from_euler, is_gimbal_lock, EulerOrder, ORDER_NAMES};
use crate::interpolation::{lerp, nlerp, slerp, Path};
use crate::matrix::to_rows;
use crate::quaternion::{
    components, conjugate, dot, from_vector, hamilton_product as mul, inverse, neg, norm,
    norm_squared, normalize, quaternion, rotate_vector, scale, vector_part,
};
use crate::rotation::{axis_direction, rotation_axis, rotation_quaternion};

/// The largest error allowed per component: answers to 3 decimals are right.
pub const TOLERANCE: f64 = 2e-3;

/// Builds one draw of `problem`; `true` when every required misconception can be told apart.
pub(crate) fn build(problem: ProblemType, seed: u64, rng: &mut Rng) -> (Exercise, bool) {
    let (mut ex, required): (Exercise, &[&str]) = match problem {
        ProblemType::Product => product(rng),
        ProblemType::AxisAngle => axis_angle(rng),
        ProblemType::Rotate => rotate(rng),
        ProblemType::BetweenVectors => between(rng),
        ProblemType::Matrix => matrix(rng),
        ProblemType::Slerp => slerp_problem(rng),
        ProblemType::Euler => euler(rng),
        ProblemType::Gimbal => gimbal(rng),
    };
    ex.problem = problem;
    ex.seed = seed;
    ex.answer_kind = problem.answer_kind();
    ex.sign = problem.sign();
    let ok = settle(&mut ex, required);
    (ex, ok)
}

fn blank(answer: Answer) -> Exercise {
    Exercise {
        problem: ProblemType::Product,
        seed: 0,
        statement: String::new(),
        formula: String::new(),
        given: Vec::new(),
        answer_kind: super::AnswerKind::Quaternion,
        sign: super::Sign::Exact,
        tolerance: TOLERANCE,
        answer,
        misconceptions: Vec::new(),
        hints: Vec::new(),
        solution: Vec::new(),
        work: None,
        takes: None,
    }
}

fn wrong(tag: &'static str, message: &str, answer: Answer) -> Misconception {
    Misconception {
        tag,
        message: message.to_string(),
        answer,
    }
}

fn hints(texts: [String; 3]) -> Vec<Hint> {
    texts
        .into_iter()
        .zip([0.1, 0.2, 0.3])
        .map(|(text, penalty)| Hint { text, penalty })
        .collect()
}

/// `q` typed in x, y, z, w order but read in the lecture's w, x, y, z order.
fn xyzw(q: DQuat) -> DQuat {
    quaternion(q.x, q.y, q.z, q.w)
}

/// A tuple given in (w, x, y, z) read as if it were (x, y, z, w).
fn misread(q: DQuat) -> DQuat {
    quaternion(q.z, q.w, q.x, q.y)
}

const COMPONENT_ORDER: &str = "These are the right numbers in x, y, z, w order: the answer is read real part first, (w, x, y, z).";

/// `1 + 2i - j` (integers or nice numbers), as text or TeX.
fn expression(q: DQuat, tex: bool) -> String {
    let mut out = String::new();
    for (value, unit) in components(q).iter().zip(["", "i", "j", "k"]) {
        if value.abs() < 1e-12 {
            continue;
        }
        let text = if tex {
            nice::tex(value.abs())
        } else {
            nice::text(value.abs())
        };
        let body = if unit.is_empty() {
            text
        } else if text == "1" {
            unit.to_string()
        } else if text.contains('/') || text.contains('√') || text.contains('\\') {
            if tex {
                format!("{text}\\,{unit}")
            } else {
                format!("({text}){unit}")
            }
        } else {
            format!("{text}{unit}")
        };
        let sign = if *value < 0.0 { "-" } else { "+" };
        if out.is_empty() {
            out = if *value < 0.0 {
                format!("-{body}")
            } else {
                body
            };
        } else {
            out = format!("{out} {sign} {body}");
        }
    }
    if out.is_empty() {
        "0".into()
    } else {
        out
    }
}

fn vector_text(v: DVec3) -> String {
    nice::tuple(&[v.x, v.y, v.z])
}

fn vector_tex(v: DVec3) -> String {
    nice::tuple_tex(&[v.x, v.y, v.z])
}

fn small_quaternion(rng: &mut Rng) -> DQuat {
    loop {
        let c = [
            rng.int(-3, 3),
            rng.int(-3, 3),
            rng.int(-3, 3),
            rng.int(-3, 3),
        ];
        if c.iter().filter(|x| **x != 0).count() >= 2 && c[1..].iter().any(|x| *x != 0) {
            return quaternion(c[0] as f64, c[1] as f64, c[2] as f64, c[3] as f64);
        }
    }
}

fn product(rng: &mut Rng) -> (Exercise, &'static [&'static str]) {
    let p = small_quaternion(rng);
    let q = small_quaternion(rng);
    let forms = ["pq", "qp", "pq*", "p^-1"];
    let form = rng.pick(&forms);
    let ordered = |a: DQuat, b: DQuat| -> DQuat {
        // The product without the cross term: (a_w b_w - a_v . b_v, a_w b_v + b_w a_v).
        let (av, bv) = (vector_part(a), vector_part(b));
        let v = bv * a.w + av * b.w;
        quaternion(a.w * b.w - av.dot(bv), v.x, v.y, v.z)
    };
    let vars = [("p", Value::quaternion(p)), ("q", Value::quaternion(q))];
    let (model, find, find_tex, source, mut wrongs, required): (DQuat, &str, &str, &str, Vec<Misconception>, &'static [&'static str]) = match form {
        "pq" => (
            mul(p, q),
            "the product p q",
            "pq",
            "p q",
            vec![
                wrong("order", "This is qp, not pq: the Hamilton product is not commutative, and swapping the factors flips the sign of the cross product p_v × q_v.", Answer::Quaternion(mul(q, p))),
                wrong("no-cross", "The cross product term p_v × q_v is missing from the vector part: pq = (p_w q_w − p_v·q_v, p_w q_v + q_w p_v + p_v × q_v).", Answer::Quaternion(ordered(p, q))),
            ],
            &["order", "no-cross", "component-order"],
        ),
        "qp" => (
            mul(q, p),
            "the product q p",
            "qp",
            "q p",
            vec![
                wrong("order", "This is pq, not qp: the Hamilton product is not commutative; here q is the left factor.", Answer::Quaternion(mul(p, q))),
                wrong("no-cross", "The cross product term q_v × p_v is missing from the vector part.", Answer::Quaternion(ordered(q, p))),
            ],
            &["order", "no-cross", "component-order"],
        ),
        "pq*" => (
            mul(p, conjugate(q)),
            "the product p q* (q* is the conjugate of q)",
            "p\\,q^*",
            "p conj(q)",
            vec![
                wrong("order", "This is q* p, not p q*: the factors are swapped.", Answer::Quaternion(mul(conjugate(q), p))),
                wrong("conjugate", "This is p q: the star means the conjugate q* = (q_w, −q_v), so negate q's vector part first.", Answer::Quaternion(mul(p, q))),
            ],
            &["order", "conjugate", "component-order"],
        ),
        _ => {
            let n2 = norm_squared(p);
            (
                inverse(p).unwrap_or(p),
                "the inverse p⁻¹",
                "p^{-1}",
                "inv(p)",
                vec![
                    wrong("conjugate-as-inverse", &format!("This is the conjugate p*. It is the inverse only when |p| = 1; here |p|² = {}, so p⁻¹ = p* / |p|².", nice::text(n2)), Answer::Quaternion(conjugate(p))),
                    wrong("norm-not-squared", "This is p* / |p|: the inverse divides by the squared norm, p⁻¹ = p* / |p|².", Answer::Quaternion(scale(conjugate(p), 1.0 / norm(p)))),
                ],
                &["conjugate-as-inverse", "norm-not-squared", "component-order"],
            )
        }
    };
    wrongs.push(wrong(
        "component-order",
        COMPONENT_ORDER,
        Answer::Quaternion(xyzw(model)),
    ));
    let mut ex = blank(Answer::Quaternion(model));
    ex.statement = format!(
        "Let p = {} and q = {}. Find {find}.",
        expression(p, false),
        expression(q, false)
    );
    ex.formula = format!(
        "p = {},\\quad q = {},\\quad {find_tex} = \\;?",
        expression(p, true),
        expression(q, true)
    );
    ex.given = vec![
        ("p", Given::Quaternion(components(p))),
        ("q", Given::Quaternion(components(q))),
        ("form", Given::Text(form.to_string())),
    ];
    ex.misconceptions = wrongs;
    ex.hints = if form == "p^-1" {
        hints([
            "The inverse is q⁻¹ = q* / |q|²: the conjugate divided by the squared norm.".into(),
            format!("|p|² = {}.", nice::text(norm_squared(p))),
            format!("p* = {}.", expression(conjugate(p), false)),
        ])
    } else {
        hints([
            "Multiply term by term with i² = j² = k² = −1, ij = k, jk = i, ki = j and ji = −k, kj = −i, ik = −j.".into(),
            "Formula (5.10): pq = (p_w q_w − p_v·q_v, p_w q_v + q_w p_v + p_v × q_v).".into(),
            format!("The real part is {}.", nice::short(model.w)),
        ])
    };
    ex.work = Some(Work::new(source, &vars, 0));
    ex.solution = vec![format!("{find_tex} = {}", expression(model, false))];
    (ex, required)
}

/// Nice integer axes; each component's sign is drawn.
const AXES: [[i32; 3]; 13] = [
    [1, 0, 0],
    [0, 1, 0],
    [0, 0, 1],
    [1, 1, 0],
    [1, 0, 1],
    [0, 1, 1],
    [1, 1, 1],
    [1, 2, 2],
    [2, 1, 2],
    [2, 2, 1],
    [0, 3, 4],
    [3, 0, 4],
    [4, 3, 0],
];

fn axis(rng: &mut Rng, table: &[[i32; 3]]) -> DVec3 {
    let a = rng.pick(table);
    let s = |rng: &mut Rng, x: i32| if rng.coin() { -x as f64 } else { x as f64 };
    DVec3::new(s(rng, a[0]), s(rng, a[1]), s(rng, a[2]))
}

const ANGLES: [Angle; 9] = [
    Angle::new(1, 6),
    Angle::new(1, 4),
    Angle::new(1, 3),
    Angle::new(1, 2),
    Angle::new(2, 3),
    Angle::new(3, 4),
    Angle::new(5, 6),
    Angle::new(1, 1),
    Angle::new(3, 2),
];

/// A unit quaternion whose components are nice: half-angles of 30, 45, 60 or 90 degrees about
/// axes whose unit vectors are nice.
fn nice_rotation(rng: &mut Rng) -> (DVec3, Angle, DQuat) {
    let n = axis(rng, &AXES[..10]);
    let angle = rng.pick(&[
        Angle::new(1, 3),
        Angle::new(1, 2),
        Angle::new(2, 3),
        Angle::new(1, 1),
    ]);
    let q = rotation_axis(n, angle.radians()).unwrap_or(DQuat::IDENTITY);
    (n, angle, q)
}

fn axis_angle(rng: &mut Rng) -> (Exercise, &'static [&'static str]) {
    let n = axis(rng, &AXES);
    let angle = rng.pick(&ANGLES);
    let theta = angle.radians();
    let unit = axis_direction(n).unwrap_or(DVec3::X);
    let model = rotation_axis(n, theta).unwrap_or(DQuat::IDENTITY);
    let v = unit * theta.sin();
    let raw = n * (theta / 2.0).sin();
    let mut ex = blank(Answer::Quaternion(model));
    ex.statement = format!(
        "Find the unit quaternion q of the rotation by θ = {} about the axis n = {}.",
        angle.degrees_text(),
        vector_text(n)
    );
    ex.formula = format!(
        "\\theta = {}^\\circ,\\quad n = {},\\quad q = \\;?",
        angle.degrees(),
        vector_tex(n)
    );
    ex.given = vec![
        ("axis", Given::Vector([n.x, n.y, n.z])),
        ("angle", Given::Number(theta)),
    ];
    ex.misconceptions = vec![
        wrong("half-angle", "This uses θ where the formula has θ/2: q = (cos(θ/2), sin(θ/2) n̂) turns by θ because q appears twice in q v q⁻¹.", Answer::Quaternion(quaternion(theta.cos(), v.x, v.y, v.z))),
        wrong("degrees", &format!("This took {} as radians: cos and sin here read radians, so write θ/2 = {} (or rad({})).", angle.degrees(), Angle::new(angle.num, angle.den * 2).radians_text(), angle.degrees() / 2), Answer::Quaternion(rotation_axis(n, angle.degrees() as f64).unwrap_or(model))),
        wrong("component-order", COMPONENT_ORDER, Answer::Quaternion(xyzw(model))),
        wrong("unnormalized-axis", &format!("The axis must be a unit vector: divide n by |n| = {} first.", nice::text(n.length())), Answer::Quaternion(quaternion((theta / 2.0).cos(), raw.x, raw.y, raw.z))),
    ];
    let half = Angle::new(angle.num, angle.den * 2);
    ex.hints = hints([
        "q = (cos(θ/2), sin(θ/2) n̂), with n̂ = n / |n| the unit axis.".into(),
        format!(
            "|n| = {}, so n̂ = {}.",
            nice::text(n.length()),
            vector_text(unit)
        ),
        format!("θ/2 = {} = {}.", half.radians_text(), half.degrees_text()),
    ]);
    ex.solution = vec![
        format!(
            "n̂ = n / |n| = {} / {} = {}",
            vector_text(n),
            nice::text(n.length()),
            vector_text(unit)
        ),
        format!(
            "θ/2 = {}: cos(θ/2) = {}, sin(θ/2) = {}",
            half.radians_text(),
            nice::text((theta / 2.0).cos()),
            nice::text((theta / 2.0).sin())
        ),
        format!(
            "q = (cos(θ/2), sin(θ/2) n̂) = {}",
            nice::short_tuple(&components(model))
        ),
    ];
    (ex, &["half-angle", "degrees", "component-order"])
}

fn rotate(rng: &mut Rng) -> (Exercise, &'static [&'static str]) {
    let (n, angle, q) = nice_rotation(rng);
    let v = loop {
        let v = DVec3::new(
            rng.int(-2, 2) as f64,
            rng.int(-2, 2) as f64,
            rng.int(-2, 2) as f64,
        );
        if v.cross(n).length() > 0.5 {
            break v;
        }
    };
    let turn = |q: DQuat| rotate_vector(q, v).unwrap_or(v);
    let model = turn(q);
    let half = rotation_axis(n, angle.radians() / 2.0).unwrap_or(q);
    let mut ex = blank(Answer::Vector(model));
    let qt = nice::tuple(&components(q));
    ex.statement = format!(
        "Let q = (w, x, y, z) = {qt} and v = {}. Find the rotated vector q v q⁻¹.",
        vector_text(v)
    );
    ex.formula = format!(
        "q = {},\\quad v = {},\\quad q\\,v\\,q^{{-1}} = \\;?",
        nice::tuple_tex(&components(q)),
        vector_tex(v)
    );
    ex.given = vec![
        ("q", Given::Quaternion(components(q))),
        ("v", Given::Vector([v.x, v.y, v.z])),
    ];
    let one_sided = vector_part(mul(q, from_vector(v)));
    ex.misconceptions = vec![
        wrong("order", "This is q⁻¹ v q: the rotation the other way. The lecture's rotation is q v q⁻¹, q on the left.", Answer::Vector(turn(conjugate(q)))),
        wrong("one-sided", "This is the vector part of q v alone: a rotation needs both sides, q v q⁻¹.", Answer::Vector(one_sided)),
        wrong("half-angle", &format!("This turns v by half of q's angle. q = (cos(θ/2), sin(θ/2) n̂) turns by θ = {}, twice the angle in its components.", angle.degrees_text()), Answer::Vector(turn(half))),
        wrong("component-order", "This reads the tuple q as (x, y, z, w); it is given real part first, (w, x, y, z).", Answer::Vector(turn(misread(q)))),
    ];
    ex.hints = hints([
        "Write v as the pure quaternion (0, v) and compute q v q⁻¹; for a unit q, q⁻¹ = q*.".into(),
        format!("q* = {}.", expression(conjugate(q), false)),
        format!(
            "q v = {}.",
            nice::short_tuple(&components(mul(q, from_vector(v))))
        ),
    ]);
    ex.work = Some(Work::new(
        "q v inv(q)",
        &[("q", Value::quaternion(q)), ("v", Value::vector(v))],
        0,
    ));
    ex.solution = vec![format!(
        "q v q⁻¹ = (0, {})",
        nice::short_tuple(&[model.x, model.y, model.z])
    )];
    (ex, &["order", "one-sided", "half-angle", "component-order"])
}

fn between(rng: &mut Rng) -> (Exercise, &'static [&'static str]) {
    let r = std::f64::consts::FRAC_1_SQRT_2;
    let table = [
        DVec3::X,
        DVec3::Y,
        DVec3::Z,
        DVec3::NEG_X,
        DVec3::NEG_Y,
        DVec3::NEG_Z,
        DVec3::new(r, r, 0.0),
        DVec3::new(0.0, r, r),
        DVec3::new(r, 0.0, r),
        DVec3::new(-r, r, 0.0),
        DVec3::new(0.0, -r, r),
        DVec3::new(r, 0.0, -r),
    ];
    let (u, v) = loop {
        let (u, v) = (rng.pick(&table), rng.pick(&table));
        if u.cross(v).length() > 0.1 {
            break (u, v);
        }
    };
    let c = u.cross(v);
    let model = normalize(quaternion(1.0 + u.dot(v), c.x, c.y, c.z)).unwrap_or(DQuat::IDENTITY);
    let theta = u.dot(v).clamp(-1.0, 1.0).acos();
    let nhat = c.normalize();
    let full = quaternion(
        theta.cos(),
        nhat.x * theta.sin(),
        nhat.y * theta.sin(),
        nhat.z * theta.sin(),
    );
    let back = normalize(quaternion(1.0 + u.dot(v), -c.x, -c.y, -c.z)).unwrap_or(model);
    let mut ex = blank(Answer::Quaternion(model));
    ex.takes = Some((u, v));
    ex.statement = format!(
        "Find a unit quaternion q that turns u = {} into v = {} (q u q⁻¹ = v).",
        vector_text(u),
        vector_text(v)
    );
    ex.formula = format!(
        "u = {},\\quad v = {},\\quad q\\,u\\,q^{{-1}} = v,\\quad q = \\;?",
        vector_tex(u),
        vector_tex(v)
    );
    ex.given = vec![
        ("u", Given::Vector([u.x, u.y, u.z])),
        ("v", Given::Vector([v.x, v.y, v.z])),
    ];
    let unscaled = quaternion(1.0 + u.dot(v), c.x, c.y, c.z);
    ex.misconceptions = vec![
        wrong("order", "This turns v into u: the axis u × v, in that order, turns u towards v.", Answer::Quaternion(back)),
        wrong("half-angle", "This turns by twice the angle between u and v: q = (cos(θ/2), sin(θ/2) n̂) with θ = angle(u, v).", Answer::Quaternion(full)),
        wrong("component-order", COMPONENT_ORDER, Answer::Quaternion(xyzw(model))),
        wrong("not-unit", "This quaternion turns u into v, but it is not a unit quaternion: divide it by its norm.", Answer::Quaternion(scale(unscaled, 2.0 / norm(unscaled) + 0.5))),
    ];
    ex.hints = hints([
        "One answer turns about the axis n = u × v by the angle θ between u and v: cos θ = u·v."
            .into(),
        format!(
            "u × v = {}, u·v = {}.",
            vector_text(c),
            nice::text(u.dot(v))
        ),
        "A shortcut: q = (1 + u·v, u × v), then divide by its norm.".into(),
    ]);
    ex.solution = vec![
        format!("u·v = {}, so θ = {}°", nice::text(u.dot(v)), nice::short(theta.to_degrees())),
        format!("n = u × v = {}, n̂ = {}", vector_text(c), vector_text(nhat)),
        format!("q = (cos(θ/2), sin(θ/2) n̂) = {}", nice::short_tuple(&components(model))),
        "Any q with q u q⁻¹ = v is right: also a turn by another angle about another axis in the plane of u + v and u × v.".into(),
    ];
    (ex, &["order", "half-angle", "component-order", "not-unit"])
}

fn matrix3(q: DQuat, row_layout: bool) -> [f64; 9] {
    let rows = to_rows(rotation_quaternion(q).unwrap_or(glam::DMat4::IDENTITY));
    let mut m = [0.0; 9];
    for r in 0..3 {
        for c in 0..3 {
            m[3 * r + c] = if row_layout { rows[c][r] } else { rows[r][c] };
        }
    }
    m
}

fn matrix(rng: &mut Rng) -> (Exercise, &'static [&'static str]) {
    let (n, angle, q) = nice_rotation(rng);
    let row = rng.coin();
    let layout = if row { "row" } else { "column" };
    let model = matrix3(q, row);
    let mut ex = blank(Answer::Matrix(model));
    let qt = nice::tuple(&components(q));
    let which = if row {
        "for the course's row-vector library (v' = v M): the transpose of R_q"
    } else {
        "R_q, for column vectors (v' = R_q v)"
    };
    ex.statement = format!("Let q = (w, x, y, z) = {qt}. Find its rotation matrix {which}. Write the 3×3 rows separated by ';'.");
    ex.formula = format!(
        "q = {},\\quad {} = \\;?",
        nice::tuple_tex(&components(q)),
        if row { "R_q^{\\mathsf T}" } else { "R_q" }
    );
    ex.given = vec![
        ("q", Given::Quaternion(components(q))),
        ("layout", Given::Text(layout.into())),
    ];
    let half = rotation_axis(n, angle.radians() / 2.0).unwrap_or(q);
    ex.misconceptions = vec![
        wrong("transpose", if row { "This is R_q itself: a row-vector library (v' = v M) needs its transpose." } else { "This is the transpose of R_q, the matrix for row vectors; for column vectors (v' = R_q v) use R_q." }, Answer::Matrix(matrix3(q, !row))),
        wrong("component-order", "This reads the tuple q as (x, y, z, w); it is given real part first, (w, x, y, z).", Answer::Matrix(matrix3(misread(q), row))),
        wrong("half-angle", &format!("This matrix turns by half of q's angle: q turns by θ = {}, twice the angle in its components.", angle.degrees_text()), Answer::Matrix(matrix3(half, row))),
    ];
    let [w, x, y, z] = components(q);
    ex.hints = hints([
        "R_q = [1−2(y²+z²), 2(xy−wz), 2(xz+wy); 2(xy+wz), 1−2(x²+z²), 2(yz−wx); 2(xz−wy), 2(yz+wx), 1−2(x²+y²)].".into(),
        if row { "The row-vector form is R_q transposed: swap rows and columns.".into() } else { "Column vectors: v' = R_q v, the matrix exactly as the lecture prints it.".into() },
        format!("The first row is {}.", model[..3].iter().map(|v| nice::short(*v)).collect::<Vec<_>>().join(", ")),
    ]);
    let s = |v: f64| nice::short(v);
    ex.solution = vec![
        format!("w = {}, x = {}, y = {}, z = {}", s(w), s(x), s(y), s(z)),
        format!("1 − 2(y² + z²) = {}, 1 − 2(x² + z²) = {}, 1 − 2(x² + y²) = {}", s(1.0 - 2.0 * (y * y + z * z)), s(1.0 - 2.0 * (x * x + z * z)), s(1.0 - 2.0 * (x * x + y * y))),
        format!("2(xy − wz) = {}, 2(xy + wz) = {}, 2(xz + wy) = {}, 2(xz − wy) = {}, 2(yz − wx) = {}, 2(yz + wx) = {}", s(2.0 * (x * y - w * z)), s(2.0 * (x * y + w * z)), s(2.0 * (x * z + w * y)), s(2.0 * (x * z - w * y)), s(2.0 * (y * z - w * x)), s(2.0 * (y * z + w * x))),
        format!("{} = [{}]", if row { "R_q^T" } else { "R_q" }, Answer::Matrix(model).short_text()),
    ];
    (ex, &["transpose", "component-order", "half-angle"])
}

fn slerp_problem(rng: &mut Rng) -> (Exercise, &'static [&'static str]) {
    let (_, _, q0) = nice_rotation(rng);
    let (_, _, mut q1) = nice_rotation(rng);
    let flip = rng.coin();
    if (dot(q0, q1) > 0.0) == flip {
        q1 = neg(q1);
    }
    let ts = [(1, 4), (1, 3), (2, 3), (3, 4)];
    let (tn, td) = rng.pick(&ts);
    let t = tn as f64 / td as f64;
    let model = slerp(q0, q1, t, Path::Shortest).unwrap_or(q0);
    let mut ex = blank(Answer::Quaternion(model));
    let tt = format!("{tn}/{td}");
    ex.statement = format!(
        "Let q0 = {} and q1 = {} (w, x, y, z), and t = {tt}. Find slerp(q0, q1, t) along the shorter arc.",
        nice::tuple(&components(q0)),
        nice::tuple(&components(q1))
    );
    ex.formula = format!(
        "q_0 = {},\\quad q_1 = {},\\quad t = \\tfrac{{{tn}}}{{{td}}}\n\\operatorname{{slerp}}(q_0, q_1, t) = \\frac{{\\sin((1-t)\\Omega)}}{{\\sin\\Omega}}\\,q_0 + \\frac{{\\sin(t\\Omega)}}{{\\sin\\Omega}}\\,q_1 = \\;?",
        nice::tuple_tex(&components(q0)),
        nice::tuple_tex(&components(q1))
    );
    ex.given = vec![
        ("q0", Given::Quaternion(components(q0))),
        ("q1", Given::Quaternion(components(q1))),
        ("t", Given::Number(t)),
    ];
    let d = dot(q0, q1);
    let near = if d < 0.0 { neg(q1) } else { q1 };
    ex.misconceptions = vec![
        wrong("nlerp", "This is nlerp, the normalized straight line: it ends in the right place but is not the constant-speed arc; use the sin weights.", Answer::Quaternion(nlerp(q0, q1, t).unwrap_or(q0))),
        wrong("lerp", "This is lerp, the straight line between the components: not a unit quaternion and not on the arc.", Answer::Quaternion(lerp(q0, near, t).unwrap_or(q0))),
        wrong("long-path", &format!("This goes the long way round. q0·q1 = {}: {}", nice::short(d), if d < 0.0 { "it is negative, so use −q1 to take the shorter arc." } else { "it is positive, so q1 itself is on the shorter arc; do not negate it." }), Answer::Quaternion(slerp(q0, q1, t, Path::Longest).unwrap_or(q0))),
        wrong("component-order", COMPONENT_ORDER, Answer::Quaternion(xyzw(model))),
    ];
    let omega = dot(q0, near).clamp(-1.0, 1.0).acos();
    ex.hints = hints([
        format!(
            "First the dot product: q0·q1 = {}.{}",
            nice::short(d),
            if d < 0.0 {
                " It is negative: use −q1 for the shorter arc."
            } else {
                ""
            }
        ),
        format!(
            "cos Ω = {}, so Ω = {} rad.",
            nice::short(d.abs()),
            nice::short(omega)
        ),
        format!(
            "The weights are sin((1−t)Ω)/sin Ω = {} and sin(tΩ)/sin Ω = {}.",
            nice::short(((1.0 - t) * omega).sin() / omega.sin()),
            nice::short((t * omega).sin() / omega.sin())
        ),
    ]);
    ex.solution = vec![
        format!(
            "q0·q1 = {}{}",
            nice::short(d),
            if d < 0.0 {
                " < 0, so q1 → −q1 = ".to_string() + &nice::tuple(&components(near))
            } else {
                String::new()
            }
        ),
        format!(
            "Ω = acos({}) = {} rad",
            nice::short(d.abs()),
            nice::short(omega)
        ),
        format!(
            "slerp = {} q0 + {} q1' = {}",
            nice::short(((1.0 - t) * omega).sin() / omega.sin()),
            nice::short((t * omega).sin() / omega.sin()),
            nice::short_tuple(&components(model))
        ),
    ];
    (ex, &["nlerp", "lerp", "long-path", "component-order"])
}

const EULER_ANGLES: [Angle; 9] = [
    Angle::new(1, 6),
    Angle::new(1, 4),
    Angle::new(1, 3),
    Angle::new(1, 2),
    Angle::new(2, 3),
    Angle::new(-1, 6),
    Angle::new(-1, 4),
    Angle::new(-1, 3),
    Angle::new(-1, 2),
];

fn order_meaning(order: EulerOrder) -> String {
    let r: Vec<String> = order
        .axes
        .iter()
        .zip(["a", "b", "c"])
        .map(|(x, a)| format!("R{}({a})", ["x", "y", "z"][*x]))
        .collect();
    if order.extrinsic {
        format!(
            "extrinsic: about the fixed axes in the order written, R = {} {} {}",
            r[2], r[1], r[0]
        )
    } else {
        format!(
            "intrinsic: about the turned body axes, R = {} {} {}",
            r[0], r[1], r[2]
        )
    }
}

fn euler(rng: &mut Rng) -> (Exercise, &'static [&'static str]) {
    let name = rng.pick(&ORDER_NAMES);
    let order = EulerOrder::parse(name).unwrap_or(EulerOrder {
        axes: [0, 1, 2],
        extrinsic: false,
    });
    let a = [
        rng.pick(&EULER_ANGLES),
        rng.pick(&EULER_ANGLES),
        rng.pick(&EULER_ANGLES),
    ];
    let r = a.map(|x| x.radians());
    let of =
        |o: EulerOrder, r: [f64; 3]| from_euler(o, r[0], r[1], r[2]).unwrap_or(DQuat::IDENTITY);
    let model = of(order, r);
    let mut ex = blank(Answer::Quaternion(model));
    ex.statement = format!(
        "Find the unit quaternion of the Euler angles a = {}, b = {}, c = {} in glam's order {name} ({}).",
        a[0].degrees_text(), a[1].degrees_text(), a[2].degrees_text(), order_meaning(order)
    );
    ex.formula = format!(
        "\\texttt{{{name}}}:\\ (a, b, c) = ({}^\\circ, {}^\\circ, {}^\\circ),\\quad q = \\;?",
        a[0].degrees(),
        a[1].degrees(),
        a[2].degrees()
    );
    ex.given = vec![
        ("order", Given::Text(name.to_string())),
        ("angles", Given::Numbers(r.to_vec())),
    ];
    let twin = EulerOrder {
        axes: order.axes,
        extrinsic: !order.extrinsic,
    };
    let mut wrongs = vec![
        wrong("intrinsic-extrinsic", &format!("This is {}: the same axes, but {}. {name} is {}.", twin.name(), if twin.extrinsic { "about the fixed world axes" } else { "about the turned body axes" }, order_meaning(order)), Answer::Quaternion(of(twin, r))),
        wrong("degrees", "This took the degrees as radians: cos and sin read radians (rad(30) or pi/6 for 30°).", Answer::Quaternion(of(order, a.map(|x| x.degrees() as f64)))),
        wrong("half-angle", "Each turn uses the full angle where the formula has half: q_x(a) = (cos(a/2), sin(a/2), 0, 0).", Answer::Quaternion(of(order, r.map(|x| 2.0 * x)))),
        wrong("component-order", COMPONENT_ORDER, Answer::Quaternion(xyzw(model))),
    ];
    for other in ORDER_NAMES {
        let o = EulerOrder::parse(other).unwrap_or(order);
        if o != order && o != twin {
            wrongs.push(wrong(
                "euler-order",
                &format!(
                    "This is the order {other} with the same angles ({}), not {name}.",
                    order_meaning(o)
                ),
                Answer::Quaternion(of(o, r)),
            ));
        }
    }
    ex.misconceptions = wrongs;
    let axis = |k: usize| ["x", "y", "z"][order.axes[k]];
    let parts: Vec<String> = (0..3)
        .map(|k| format!("q_{}({})", axis(k), a[k].degrees_text()))
        .collect();
    let product_text = if order.extrinsic {
        format!("{} {} {}", parts[2], parts[1], parts[0])
    } else {
        parts.join(" ")
    };
    ex.hints = hints([
        format!("{name} is {}.", order_meaning(order)),
        format!("As quaternions: q = {product_text}."),
        "Each factor is a turn about one axis: q_x(a) = (cos(a/2), sin(a/2), 0, 0), and so on."
            .into(),
    ]);
    let elem: Vec<DQuat> = (0..3)
        .map(|k| rotation_axis(DVec3::AXES[order.axes[k]], r[k]).unwrap_or(DQuat::IDENTITY))
        .collect();
    let (f, g, h) = if order.extrinsic {
        (elem[2], elem[1], elem[0])
    } else {
        (elem[0], elem[1], elem[2])
    };
    ex.solution = vec![
        format!("q = {product_text}"),
        format!("q = {}", nice::short_tuple(&components(model))),
    ];
    ex.work = Some(Work::new(
        "f g h",
        &[
            ("f", Value::quaternion(f)),
            ("g", Value::quaternion(g)),
            ("h", Value::quaternion(h)),
        ],
        1,
    ));
    (
        ex,
        &[
            "intrinsic-extrinsic",
            "euler-order",
            "degrees",
            "half-angle",
            "component-order",
        ],
    )
}

fn gimbal(rng: &mut Rng) -> (Exercise, &'static [&'static str]) {
    let scenario = rng.below(4);
    let tait = &ORDER_NAMES[..6];
    let tait_ex = &ORDER_NAMES[12..18];
    let proper = [&ORDER_NAMES[6..12], &ORDER_NAMES[18..24]].concat();
    let names: Vec<&str> = if scenario == 3 {
        proper
    } else {
        [tait, tait_ex].concat()
    };
    let name = rng.pick(&names);
    let order = EulerOrder::parse(name).unwrap_or(EulerOrder {
        axes: [0, 1, 2],
        extrinsic: false,
    });
    let outer = [
        Angle::new(1, 6),
        Angle::new(1, 4),
        Angle::new(1, 3),
        Angle::new(-1, 6),
        Angle::new(-1, 3),
        Angle::new(2, 3),
    ];
    let mut a = [rng.pick(&outer), rng.pick(&outer), rng.pick(&outer)];
    let (tag, message): (&'static str, String) = match scenario {
        0 => {
            a[1] = Angle::new(1, 2);
            ("missed-lock", "The middle angle is 90°: the first and last axes line up, so one degree of freedom is lost. This is gimbal lock.".into())
        }
        1 => {
            a[1] = Angle::new(-1, 2);
            (
                "negative-angle",
                "The middle angle is −90°: that locks the gimbal too, just as +90° does.".into(),
            )
        }
        2 => {
            if rng.coin() {
                a[0] = Angle::new(1, 2);
            } else {
                a[2] = Angle::new(1, 2);
            }
            ("outer-angle", "Only the middle angle decides gimbal lock; an outer angle of 90° does not line two axes up.".into())
        }
        _ => {
            a[1] = rng.pick(&[Angle::new(1, 2), Angle::new(0, 1), Angle::new(1, 1)]);
            ("proper-euler", format!("{name} is a proper Euler order (first axis = last axis): it locks when the middle angle is 0° or 180°, not 90°."))
        }
    };
    let r = a.map(|x| x.radians());
    let q = from_euler(order, r[0], r[1], r[2]).unwrap_or(DQuat::IDENTITY);
    let locked = is_gimbal_lock(q, order).unwrap_or(false);
    let mut ex = blank(Answer::YesNo(locked));
    ex.statement = format!(
        "A pose is given by the Euler angles a = {}, b = {}, c = {} in glam's order {name} ({}). Is it in gimbal lock? Answer yes or no.",
        a[0].degrees_text(), a[1].degrees_text(), a[2].degrees_text(), order_meaning(order)
    );
    ex.formula = format!("\\texttt{{{name}}}:\\ (a, b, c) = ({}^\\circ, {}^\\circ, {}^\\circ),\\quad \\text{{gimbal lock?}}", a[0].degrees(), a[1].degrees(), a[2].degrees());
    ex.given = vec![
        ("order", Given::Text(name.to_string())),
        ("angles", Given::Numbers(r.to_vec())),
    ];
    ex.misconceptions = vec![wrong(tag, &message, Answer::YesNo(!locked))];
    ex.hints = hints([
        "Gimbal lock depends only on the middle angle b.".into(),
        "Tait-Bryan orders (three different axes) lock at b = ±90°; proper Euler orders (first axis = last) at b = 0° or 180°.".into(),
        format!("Here b = {} and {name} is {}.", a[1].degrees_text(), if order.is_proper() { "a proper Euler order" } else { "a Tait-Bryan order" }),
    ]);
    ex.solution = vec![
        format!(
            "{name} is {} order; b = {}.",
            if order.is_proper() {
                "a proper Euler"
            } else {
                "a Tait-Bryan"
            },
            a[1].degrees_text()
        ),
        format!(
            "So the pose is {}in gimbal lock: the answer is {}.",
            if locked { "" } else { "not " },
            if locked { "yes" } else { "no" }
        ),
    ];
    // The required tag is this seed's scenario.
    let required: &'static [&'static str] = match tag {
        "missed-lock" => &["missed-lock"],
        "negative-angle" => &["negative-angle"],
        "outer-angle" => &["outer-angle"],
        _ => &["proper-euler"],
    };
    (ex, required)
}
