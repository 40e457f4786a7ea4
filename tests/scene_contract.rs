//! The scene contract (`crate/scenes/mod.rs`), checked for every scene: the state as given
//! comes back field for field, applying a scene's own state changes nothing, a refused field is
//! named and keeps its value before, and the records cross to JavaScript with their names and
//! TypeScript types. Natively and in Chromium (where the scene classes are also driven through
//! plain JS objects).

mod common;

use common::contract::*;
use quaternion_playground::record::Field;
use quaternion_playground::scenes::Scene;
use wasm_bindgen_test::*;

wasm_bindgen_test_configure!(run_in_browser);

mod slerp {
    use super::*;
    use quaternion_playground::scenes::slerp::*;

    /// Every field changed; the axis unnormalized and the angle past a whole turn, as typed.
    fn given() -> SlerpState {
        SlerpState {
            start: [2.0, 0.0, 0.0, 7.0],
            end: [0.0, -3.0, 4.0, -0.1],
            t: 0.75,
            shortest: false,
            follow: "nlerp".into(),
            traced: "z".into(),
            drag: "end".into(),
            camera: [1.25, -0.5],
            play: false,
        }
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn the_state_comes_back_exactly_as_given() {
        contract_holds::<SlerpScene>(given());
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn the_defaults_are_30_degrees_about_z_to_150_about_1_1_0_at_t_0_3() {
        let d = SlerpScene::defaults();
        assert_eq!(d.start, [0.0, 0.0, 1.0, 30f64.to_radians()]);
        assert_eq!(d.end, [1.0, 1.0, 0.0, 150f64.to_radians()]);
        assert_eq!((d.t, d.shortest, d.play), (0.3, true, true));
        assert_eq!(
            (d.follow.as_str(), d.traced.as_str(), d.drag.as_str()),
            ("slerp", "y", "orbit")
        );
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn a_zero_axis_or_an_unknown_choice_is_refused_by_name_and_the_value_stays() {
        let mut s = SlerpScene::default();
        let zero = SlerpPatch {
            start: Some([0.0, 0.0, 0.0, 1.0]),
            ..Default::default()
        };
        refuses(&mut s, zero, "start", "no direction");
        let nan = SlerpPatch {
            t: Some(f64::NAN),
            ..Default::default()
        };
        refuses(&mut s, nan, "t", "finite");
        let cubic = SlerpPatch {
            follow: Some("cubic".into()),
            ..Default::default()
        };
        refuses(&mut s, cubic, "follow", "lerp, nlerp, slerp");
        let w = SlerpPatch {
            traced: Some("w".into()),
            ..Default::default()
        };
        refuses(&mut s, w, "traced", "x, y, z");
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn one_bad_field_does_not_stop_the_others() {
        let mut s = SlerpScene::default();
        let refused = s.set_state(SlerpPatch {
            start: Some([0.0, 0.0, 0.0, 1.0]),
            t: Some(0.9),
            ..Default::default()
        });
        assert_eq!(refused.len(), 1);
        assert_eq!(s.state().t, 0.9);
        assert_eq!(s.state().start, SlerpScene::defaults().start);
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn the_readouts_of_90_degrees_about_x_at_half_way_are_45_degrees_about_x() {
        // slerp(1, (cos 45°, sin 45°, 0, 0), 1/2) = (cos 22.5°, sin 22.5°, 0, 0); Omega = 45°
        // (half the 90° rotation); the weights are sin(Omega/2)/sin(Omega) each.
        let mut s = SlerpScene::default();
        let refused = s.set_state(SlerpPatch {
            start: Some([1.0, 0.0, 0.0, 0.0]),
            end: Some([1.0, 0.0, 0.0, std::f64::consts::FRAC_PI_2]),
            t: Some(0.5),
            ..Default::default()
        });
        assert!(refused.is_empty());
        let r = s.readouts();
        let c = 22.5f64.to_radians();
        common::assert_all_close("slerp", &r.slerp, &[c.cos(), c.sin(), 0.0, 0.0], 1e-15);
        common::assert_close("omega", r.omega, 45f64.to_radians(), 1e-15);
        let w = c.sin() / 45f64.to_radians().sin();
        common::assert_all_close("weights", &r.weights, &[w, w], 1e-15);
        assert!(!r.flipped);
        // Slerp turns 90° over t in [0, 1]: 2 Omega = pi/2 rad per unit t.
        let speed = r.speed_slerp.expect("defined");
        common::assert_close("slerp speed", speed, std::f64::consts::FRAC_PI_2, 1e-6);
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn the_records_declare_their_link_names_and_typescript_types() {
        let fields = declared_fields::<SlerpState>();
        assert_eq!(fields[0], "start: [number, number, number, number]");
        assert_eq!(fields[2], "t: number");
        assert_eq!(fields[3], "shortest: boolean");
        assert_eq!(fields[4], "follow: string");
        assert_eq!(fields.len(), 9);
        let names = value_names(&given().to_value());
        let declared: Vec<&str> = fields
            .iter()
            .map(|f| f.split(':').next().unwrap())
            .collect();
        assert_eq!(
            names, declared,
            "the value carries the declared names in order"
        );
        assert!(
            declared_fields::<SlerpReadouts>().contains(&"speedLerp: number | null".to_string())
        );
    }
}

mod calculator {
    use super::*;
    use quaternion_playground::scenes::calculator::*;

    fn given() -> CalculatorState {
        CalculatorState {
            source: "p q\n# a comment\n(1 + 2i)".into(),
            p: "(1 + k)/sqrt(2)".into(),
            q: "  3i ".into(),
            decimals: "10".into(),
        }
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn the_state_comes_back_exactly_as_typed() {
        contract_holds::<CalculatorScene>(given());
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn p_and_q_are_the_values_of_their_expressions() {
        // p = 1 + i + 2j and q = 2 + j + k by default (the algebra scene's); 2i(1 + j) = 2i + 2k
        // since i j = k.
        let mut s = CalculatorScene::default();
        assert_eq!(s.readouts().p, [1.0, 1.0, 2.0, 0.0]);
        assert_eq!(s.readouts().q, [2.0, 0.0, 1.0, 1.0]);
        assert!(s
            .set_state(CalculatorPatch {
                q: Some("2i (1 + j)".into()),
                decimals: Some("2".into()),
                ..Default::default()
            })
            .is_empty());
        assert_eq!(s.readouts().q, [0.0, 2.0, 0.0, 2.0]);
        assert_eq!(s.readouts().digits, 2.0);
    }

    #[wasm_bindgen_test(unsupported = test)]
    fn a_factor_that_does_not_evaluate_is_refused_and_the_one_before_stays() {
        let mut s = CalculatorScene::default();
        let bad = CalculatorPatch {
            q: Some("1 +".into()),
            ..Default::default()
        };
        refuses(&mut s, bad, "q", "column 4");
        let vector = CalculatorPatch {
            p: Some("vec(1 + 2i + 3j)".into()),
            ..Default::default()
        };
        refuses(&mut s, vector, "p", "not a vector");
        let digits = CalculatorPatch {
            decimals: Some("7".into()),
            ..Default::default()
        };
        refuses(&mut s, digits, "decimals", "one of 0, 1, 2");
        assert_eq!(s.readouts().q, [2.0, 0.0, 1.0, 1.0]);
    }
}

mod benchmark {
    use super::*;
    use quaternion_playground::scenes::benchmark::*;

    #[wasm_bindgen_test(unsupported = test)]
    fn the_n_chosen_comes_back_and_an_unknown_n_is_refused() {
        contract_holds::<BenchmarkScene>(BenchmarkState { n: "65536".into() });
        assert_eq!(BenchmarkScene::defaults().n, "4096");
        let mut s = BenchmarkScene::default();
        let bad = BenchmarkPatch {
            n: Some("1000".into()),
        };
        refuses(&mut s, bad, "n", "64, 4096, 65536");
        assert_eq!(s.readouts().n, 4096.0);
        assert_eq!(s.readouts().bar_count, 0.0);
    }
}

#[cfg(target_arch = "wasm32")]
mod in_the_browser {
    use crate::common::browser::{js_get, js_object};
    use js_sys::Array;
    use quaternion_playground::bindings::SlerpScene;
    use wasm_bindgen::{JsCast, JsValue};
    use wasm_bindgen_test::*;

    #[wasm_bindgen_test]
    fn a_scene_class_takes_and_gives_plain_objects_with_the_link_names() {
        let ctx = crate::common::browser::canvas(200, 200);
        let mut scene = SlerpScene::new(ctx, 200.0, 200.0, 1.0).expect("scene");
        let start: Array = [2.0, 0.0, 0.0, 7.0]
            .iter()
            .map(|v| JsValue::from_f64(*v))
            .collect();
        let patch = js_object(&[
            ("start", start.into()),
            ("t", JsValue::from_f64(0.25)),
            ("shortest", JsValue::FALSE),
        ]);
        let refused: Array = scene
            .set_state(patch.unchecked_ref())
            .expect("object")
            .unchecked_into();
        assert_eq!(refused.length(), 0);
        let state: JsValue = scene.state().into();
        assert_eq!(js_get(&state, "t").as_f64(), Some(0.25));
        assert_eq!(js_get(&state, "shortest").as_bool(), Some(false));
        let given: Array = js_get(&state, "start").unchecked_into();
        assert_eq!(
            given.get(0).as_f64(),
            Some(2.0),
            "the axis as given, not normalized"
        );
        assert_eq!(
            given.get(3).as_f64(),
            Some(7.0),
            "the angle as given, not wrapped"
        );
        let readouts: JsValue = scene.readouts().into();
        assert_eq!(js_get(&readouts, "t").as_f64(), Some(0.25));
        assert!(Array::is_array(&js_get(&readouts, "slerpPower")));
    }

    #[wasm_bindgen_test]
    fn a_value_of_the_wrong_type_is_refused_by_name_and_a_non_object_throws() {
        let ctx = crate::common::browser::canvas(200, 200);
        let mut scene = SlerpScene::new(ctx, 200.0, 200.0, 1.0).expect("scene");
        let patch = js_object(&[
            ("t", JsValue::from_str("abc")),
            ("follow", JsValue::from_str("nlerp")),
        ]);
        let refused: Array = scene
            .set_state(patch.unchecked_ref())
            .expect("object")
            .unchecked_into();
        assert_eq!(refused.length(), 1);
        let r = refused.get(0);
        assert_eq!(js_get(&r, "name").as_string().as_deref(), Some("t"));
        assert_eq!(
            js_get(&r, "message").as_string().as_deref(),
            Some("expected a number, got a text")
        );
        let state: JsValue = scene.state().into();
        assert_eq!(js_get(&state, "t").as_f64(), Some(0.3), "t stays");
        assert_eq!(
            js_get(&state, "follow").as_string().as_deref(),
            Some("nlerp"),
            "the rest applies"
        );
        assert!(scene
            .set_state(JsValue::from_f64(3.0).unchecked_ref())
            .is_err());
    }
}
