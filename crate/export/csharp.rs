//! The C# writer: NUnit tests (also the Unity Test Framework, which is NUnit), for
//! `System.Numerics` or `UnityEngine` types. The adapter class at the top is the only part a
//! student edits.

use super::cases::{Case, Expected, Operation};
use super::{literal, Header};

const SYSTEM_NUMERICS: &str = r#"// ============================ ADAPTER: edit this section ============================
// The tests reach your quaternion code only through QpAdapter. Point the usings and the bodies
// at your own types; leave the method names and signatures alone. They take and return double;
// float types are fine (the tolerances allow for them). Defaults: System.Numerics, where
//   new Quaternion(x, y, z, w) takes w LAST, Matrix4x4 is for row vectors (v' = v M, M11..M44),
//   CreateFromAxisAngle and CreateFromYawPitchRoll take radians.
using Quat = System.Numerics.Quaternion;
using Vec3 = System.Numerics.Vector3;
using Mat4 = System.Numerics.Matrix4x4;

public static class QpAdapter
{
    public static Quat MakeQuat(double w, double x, double y, double z) => new Quat((float)x, (float)y, (float)z, (float)w);
    public static double W(Quat q) => q.W;
    public static double X(Quat q) => q.X;
    public static double Y(Quat q) => q.Y;
    public static double Z(Quat q) => q.Z;
    public static Vec3 MakeVec3(double x, double y, double z) => new Vec3((float)x, (float)y, (float)z);
    public static double[] Components(Vec3 v) => new double[] { v.X, v.Y, v.Z };
    // The entry in row `row`, column `col` (M11 is (0, 0)).
    public static double Entry(Mat4 m, int row, int col)
    {
        float[] e = { m.M11, m.M12, m.M13, m.M14, m.M21, m.M22, m.M23, m.M24,
                      m.M31, m.M32, m.M33, m.M34, m.M41, m.M42, m.M43, m.M44 };
        return e[4 * row + col];
    }
    public static Quat Product(Quat p, Quat q) => p * q;  // the Hamilton product pq
    public static Quat Conjugate(Quat q) => Quat.Conjugate(q);
    public static Quat Inverse(Quat q) => Quat.Inverse(q);  // q* / |q|^2
    public static double Norm(Quat q) => q.Length();
    public static Quat RotationAxis(Vec3 axis, double radians) => Quat.CreateFromAxisAngle(axis, (float)radians);
    public static Mat4 RotationQuaternion(Quat q) => Mat4.CreateFromQuaternion(q);  // R_q transposed
    public static Vec3 Rotate(Quat q, Vec3 v) => Vec3.Transform(v, q);
    public static Quat Slerp(Quat q0, Quat q1, double t) => Quat.Slerp(q0, q1, (float)t);
    // CreateFromYawPitchRoll(yaw, pitch, roll), radians: roll about z, then pitch about x, then yaw about y.
    public static Quat FromEuler(double yaw, double pitch, double roll) => Quat.CreateFromYawPitchRoll((float)yaw, (float)pitch, (float)roll);
}
// ============================ end of the adapter ============================
"#;

const UNITY: &str = r#"// ============================ ADAPTER: edit this section ============================
// The tests reach your quaternion code only through QpAdapter. Point the usings and the bodies
// at your own types; leave the method names and signatures alone. They take and return double;
// float types are fine (the tolerances allow for them). Defaults: UnityEngine, where
//   new Quaternion(x, y, z, w) takes w LAST, Matrix4x4 is for column vectors (m[row, col]),
//   AngleAxis and Euler take DEGREES (the tests pass radians; the adapter converts).
// Unity's documentation does not say whether Quaternion.Inverse divides by |q|^2; if the
// non-unit inverse cases fail for UnityEngine.Quaternion itself, it returns the conjugate.
using Quat = UnityEngine.Quaternion;
using Vec3 = UnityEngine.Vector3;
using Mat4 = UnityEngine.Matrix4x4;

public static class QpAdapter
{
    const double Degrees = 180.0 / System.Math.PI;
    public static Quat MakeQuat(double w, double x, double y, double z) => new Quat((float)x, (float)y, (float)z, (float)w);
    public static double W(Quat q) => q.w;
    public static double X(Quat q) => q.x;
    public static double Y(Quat q) => q.y;
    public static double Z(Quat q) => q.z;
    public static Vec3 MakeVec3(double x, double y, double z) => new Vec3((float)x, (float)y, (float)z);
    public static double[] Components(Vec3 v) => new double[] { v.x, v.y, v.z };
    public static double Entry(Mat4 m, int row, int col) => m[row, col];
    public static Quat Product(Quat p, Quat q) => p * q;  // the Hamilton product pq
    public static Quat Conjugate(Quat q) => new Quat(-q.x, -q.y, -q.z, q.w);
    public static Quat Inverse(Quat q) => Quat.Inverse(q);
    public static double Norm(Quat q) => System.Math.Sqrt(Quat.Dot(q, q));
    public static Quat RotationAxis(Vec3 axis, double radians) => Quat.AngleAxis((float)(radians * Degrees), axis);
    public static Mat4 RotationQuaternion(Quat q) => Mat4.Rotate(q);  // R_q
    public static Vec3 Rotate(Quat q, Vec3 v) => q * v;
    public static Quat Slerp(Quat q0, Quat q1, double t) => Quat.Slerp(q0, q1, (float)t);
    // Quaternion.Euler(x, y, z) in degrees: z about z, then x about x, then y about y.
    public static Quat FromEuler(double x, double y, double z) => Quat.Euler((float)x, (float)y, (float)z);
}
// ============================ end of the adapter ============================
"#;

const CHECKS: &str = r#"
// ---- The comparisons (no need to edit below this line) ----
public static class QpCheck
{
    static string List(double[] v) => "(" + string.Join(", ", System.Array.ConvertAll(v, x => x.ToString("G9", System.Globalization.CultureInfo.InvariantCulture))) + ")";

    static double Worst(double[] got, double[] want, double sign, out int at)
    {
        double d = 0.0; at = 0;
        for (int i = 0; i < got.Length; i++)
        {
            double e = System.Math.Abs(got[i] - sign * want[i]);
            if (!(e <= d)) { d = double.IsNaN(e) ? double.PositiveInfinity : e; at = i; }
        }
        return d;
    }

    public static void Close(string id, string formula, double[] got, double[] want, double tolerance, bool eitherSign)
    {
        double d = Worst(got, want, 1.0, out int at);
        if (eitherSign)
        {
            double dNeg = Worst(got, want, -1.0, out int atNeg);
            if (dNeg < d) { d = dNeg; at = atNeg; }
        }
        string message = "case " + id + " checks " + formula + "\n  expected " + List(want) + "\n  got      " + List(got)
            + "\n  largest difference " + d.ToString("G3", System.Globalization.CultureInfo.InvariantCulture) + " at component " + at
            + ", tolerance " + tolerance.ToString("G3", System.Globalization.CultureInfo.InvariantCulture) + (eitherSign ? " (q or -q: the same rotation)" : "");
        Assert.That(d <= tolerance, Is.True, message);
    }

    public static void QuatClose(string id, string formula, Quat q, double w, double x, double y, double z, double tolerance, bool eitherSign) =>
        Close(id, formula, new double[] { QpAdapter.W(q), QpAdapter.X(q), QpAdapter.Y(q), QpAdapter.Z(q) }, new double[] { w, x, y, z }, tolerance, eitherSign);

    public static void Vector(string id, string formula, Vec3 v, double x, double y, double z, double tolerance) =>
        Close(id, formula, QpAdapter.Components(v), new double[] { x, y, z }, tolerance, false);

    public static void Scalar(string id, string formula, double got, double want, double tolerance) =>
        Close(id, formula, new double[] { got }, new double[] { want }, tolerance, false);

    // want: the 16 entries row by row, entry (row, col) as the library holds it.
    public static void Matrix(string id, string formula, Mat4 m, double[] want, double tolerance)
    {
        double[] got = new double[16];
        for (int r = 0; r < 4; r++)
            for (int c = 0; c < 4; c++) got[4 * r + c] = QpAdapter.Entry(m, r, c);
        Close(id, formula, got, want, tolerance, false);
    }
}
"#;

/// A C# string literal.
fn string(text: &str) -> String {
    let mut s = String::from("\"");
    for c in text.chars() {
        match c {
            '"' => s.push_str("\\\""),
            '\\' => s.push_str("\\\\"),
            _ => s.push(c),
        }
    }
    s.push('"');
    s
}

fn quat(q: &[f64; 4]) -> String {
    format!(
        "QpAdapter.MakeQuat({}, {}, {}, {})",
        literal(q[0]),
        literal(q[1]),
        literal(q[2]),
        literal(q[3])
    )
}

fn vec3(v: &[f64; 3]) -> String {
    format!(
        "QpAdapter.MakeVec3({}, {}, {})",
        literal(v[0]),
        literal(v[1]),
        literal(v[2])
    )
}

fn call(operation: &Operation) -> String {
    match operation {
        Operation::Product { p, q } => format!("QpAdapter.Product({}, {})", quat(p), quat(q)),
        Operation::Conjugate { q } => format!("QpAdapter.Conjugate({})", quat(q)),
        Operation::Inverse { q } => format!("QpAdapter.Inverse({})", quat(q)),
        Operation::Norm { q } => format!("QpAdapter.Norm({})", quat(q)),
        Operation::RotationAxis { axis, angle } => {
            format!(
                "QpAdapter.RotationAxis({}, {})",
                vec3(axis),
                literal(*angle)
            )
        }
        Operation::RotationQuaternion { q } => format!("QpAdapter.RotationQuaternion({})", quat(q)),
        Operation::Rotate { q, v } => format!("QpAdapter.Rotate({}, {})", quat(q), vec3(v)),
        Operation::Slerp { q0, q1, t } => format!(
            "QpAdapter.Slerp({}, {}, {})",
            quat(q0),
            quat(q1),
            literal(*t)
        ),
        Operation::FromEuler { args } => format!(
            "QpAdapter.FromEuler({}, {}, {})",
            literal(args[0]),
            literal(args[1]),
            literal(args[2])
        ),
    }
}

fn check(case: &Case) -> String {
    let id = string(&case.id);
    let formula = string(case.formula);
    let tol = literal(case.tolerance);
    let got = call(&case.operation);
    match &case.expected {
        Expected::Quaternion { value, either_sign } => format!(
            "        QpCheck.QuatClose({id}, {formula},\n            {got},\n            {}, {}, {}, {}, {tol}, {either_sign});\n",
            literal(value[0]),
            literal(value[1]),
            literal(value[2]),
            literal(value[3])
        ),
        Expected::Vector(v) => format!(
            "        QpCheck.Vector({id}, {formula},\n            {got},\n            {}, {}, {}, {tol});\n",
            literal(v[0]),
            literal(v[1]),
            literal(v[2])
        ),
        Expected::Scalar(s) => format!(
            "        QpCheck.Scalar({id}, {formula}, {got}, {}, {tol});\n",
            literal(*s)
        ),
        Expected::Matrix(rows) => {
            let entries: Vec<String> = rows
                .iter()
                .map(|r| r.iter().map(|v| literal(*v)).collect::<Vec<_>>().join(", "))
                .collect();
            format!(
                "        QpCheck.Matrix({id}, {formula}, {got}, new double[] {{\n            {}}}, {tol});\n",
                entries.join(",\n            ")
            )
        }
    }
}

/// The whole C# file.
pub(crate) fn write(header: &Header, cases: &[Case]) -> String {
    let mut out = String::new();
    for line in header.provenance(cases.len()) {
        out.push_str(&format!("// {line}\n"));
    }
    if header.framework == "unity" {
        out.push_str("// Unity Test Framework: put this file in a folder with an Editor test assembly definition\n// (Window > General > Test Runner > Create EditMode Test Assembly Folder) and run it from the Test Runner.\n");
    } else {
        out.push_str("// NUnit: add it to a test project (dotnet new nunit) that references your library; run dotnet test.\n");
    }
    out.push_str("// Each case prints, when it fails, the lecture's formula it checks, both values and the\n// largest difference.\n\nusing NUnit.Framework;\n");
    out.push_str(if header.convention.id == "unity" {
        UNITY
    } else {
        SYSTEM_NUMERICS
    });
    out.push_str(CHECKS);
    out.push_str("\n[TestFixture]\npublic class QuaternionPlaygroundTests\n{\n");
    for (n, case) in cases.iter().enumerate() {
        out.push_str(&format!(
            "    // {}\n    [Test]\n    public void Case{:02}_{}()\n    {{\n",
            case.title.replace('\n', " "),
            n + 1,
            case.id
        ));
        out.push_str(&check(case));
        out.push_str("    }\n\n");
    }
    out.push_str("}\n");
    out
}
