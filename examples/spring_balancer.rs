//! Designs a gravity-balancing spring for the Franka Panda's shoulder (joint 2) and draws the
//! shoulder torque with and without it.
//!
//! The spring runs from an anchor on link 1, `a` above the shoulder axis, to an eye on link 2
//! (the upper arm). Two designs over the shoulder's whole range and three elbow angles:
//!
//! 1. **Linear**: a zero-length spring with its eye on the upper arm's axis, `b` from the
//!    shoulder: the torque is affine in the stiffness `k` (`balance_linear`).
//! 2. **Nonlinear**: a catalogue spring (2 kN/m, 5 cm free length) whose eye position on
//!    link 2 is fitted (`balance_nonlinear`, with the exact Jacobian from the generated code
//!    evaluated with dual numbers): with a free length the torque is not affine in the eye.
//!
//! ```sh
//! cargo run --example spring_balancer                     # writes target/spring_balancer.svg
//! cargo run --example spring_balancer -- /tmp/shoulder.svg
//! ```

use constrained_statics::balance::{
    balance_linear, balance_nonlinear, LinearBalanceOptions, NonlinearBalanceOptions,
};
use constrained_statics::nalgebra::{SMatrix, SVector, Vector1, Vector2, U1, U2};
use constrained_statics::ConstrainedStatics;
use num_dual::DualSVec64;
use plotters::prelude::*;

/// The Panda from its published URDF with one spring at the shoulder. The parameters are of a
/// generic scalar so that the nonlinear design can differentiate through them.
#[derive(ConstrainedStatics)]
#[statics(urdf = "tests/robots/panda.urdf")]
#[statics(
    frame(anchor, link = panda_link1, xyz = [0.0, 0.0, a]),
    frame(eye, link = panda_link2, xyz = [ex, ey, 0.0])
)]
#[statics(spring(shoulder, between = [anchor, eye], stiffness = k, rest_length = l0))]
struct BalancedPanda<T> {
    /// Anchor height above the shoulder axis, m.
    a: T,
    /// Eye on link 2 (`-y` runs along the upper arm), m.
    ex: T,
    ey: T,
    /// Stiffness, N/m.
    k: T,
    /// Free length, m.
    l0: T,
}

type Q = SVector<f64, 8>;

const ANCHOR: f64 = 0.2;
const EYE_ALONG_ARM: f64 = 0.1;
const FREE_LENGTH: f64 = 0.05;
const CATALOGUE_STIFFNESS: f64 = 2000.0;
const ELBOWS: [f64; 3] = [-0.4, -1.2, -2.0];

/// The pose with shoulder angle `q2` and elbow angle `q4`, the wrist as in the ready pose.
fn pose(q2: f64, q4: f64) -> Q {
    Q::from([0.0, q2, 0.0, q4, 0.0, 1.6, 0.8, 0.0])
}

/// The shoulder torque with the spring `(k, eye, free length)`.
fn shoulder_torque(k: f64, eye: [f64; 2], l0: f64, q: &Q) -> f64 {
    let robot = BalancedPanda {
        a: ANCHOR,
        ex: eye[0],
        ey: eye[1],
        k,
        l0,
    };
    robot.gravity_torque(q)[1]
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let limits = BalancedPanda::<f64>::JOINT_LIMITS[1];
    let (lo, hi) = (limits.lower, limits.upper);
    let steps = 60;
    let shoulder = |i: usize| lo + (hi - lo) * i as f64 / steps as f64;
    let poses: Vec<Q> = ELBOWS
        .iter()
        .flat_map(|&q4| (0..=steps).map(move |i| pose(shoulder(i), q4)))
        .collect();
    // Balance the shoulder only (the spring acts on no other joint).
    let mut weights = SVector::<f64, 8>::zeros();
    weights[1] = 1.0;

    // 1. A zero-length spring on the arm's axis: τ is affine in k.
    let eye_on_axis = [0.0, -EYE_ALONG_ARM];
    let linear = balance_linear(
        &poses,
        |th: &Vector1<f64>, q: &Q| {
            let robot = BalancedPanda {
                a: ANCHOR,
                ex: eye_on_axis[0],
                ey: eye_on_axis[1],
                k: th[0],
                l0: 0.0,
            };
            robot.gravity_torque(q)
        },
        &LinearBalanceOptions {
            weights,
            probe_scales: Vector1::new(1000.0),
            ..LinearBalanceOptions::default()
        },
    )?;
    let k_linear = linear.theta[0];
    println!("Franka Panda, shoulder (panda_joint2) over [{lo:.3}, {hi:.3}] rad, elbow at {ELBOWS:?} rad");
    println!("anchor {ANCHOR} m above the shoulder on panda_link1\n");
    println!("1. zero-length spring, eye {EYE_ALONG_ARM} m along the upper arm (linear in k)");
    println!("   k = {k_linear:.1} N/m");
    println!(
        "   shoulder torque RMS {:.2} -> {:.2} N·m, max {:.2} -> {:.2} N·m ({:.1} % of the RMS left)",
        linear.rms_before,
        linear.rms_after,
        linear.max_before,
        linear.max_after,
        100.0 * linear.reduction
    );

    // 2. A catalogue spring with a free length: the eye's position, nonlinear; the Jacobian
    // from the generated code with dual numbers (one derivative per parameter).
    type D = DualSVec64<2>;
    let seed = |v: f64, j: usize| D::from_re(v).derivative(j);
    let residual = |th: &Vector2<f64>, q: &Q| {
        let robot = BalancedPanda {
            a: D::from(ANCHOR),
            ex: seed(th[0], 0),
            ey: seed(th[1], 1),
            k: D::from(CATALOGUE_STIFFNESS),
            l0: D::from(FREE_LENGTH),
        };
        let tau = robot.gravity_torque(&q.map(D::from));
        let jacobian = SMatrix::<f64, 8, 2>::from_fn(|i, j| tau[i].eps.unwrap_generic(U2, U1)[j]);
        (tau.map(|t| t.re), jacobian)
    };
    let start = Vector2::new(eye_on_axis[0], eye_on_axis[1]);
    let nonlinear = balance_nonlinear(
        &poses,
        &start,
        residual,
        &NonlinearBalanceOptions {
            weights,
            scales: Vector2::new(0.1, 0.1),
            ..NonlinearBalanceOptions::default()
        },
    )?;
    let eye2 = [nonlinear.theta[0], nonlinear.theta[1]];
    println!(
        "\n2. catalogue spring k = {CATALOGUE_STIFFNESS} N/m, free length {FREE_LENGTH} m; eye position fitted (Levenberg–Marquardt, {} iterations)",
        nonlinear.iterations
    );
    println!(
        "   eye at ({:.4}, {:.4}) m on panda_link2",
        eye2[0], eye2[1]
    );
    println!(
        "   shoulder torque RMS {:.2} -> {:.2} N·m, max {:.2} -> {:.2} N·m ({:.1} % of the RMS left)",
        linear.rms_before,
        nonlinear.final_rms,
        linear.max_before,
        nonlinear.final_max,
        100.0 * nonlinear.final_rms / linear.rms_before
    );

    let path = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "target/spring_balancer.svg".to_string());
    draw(
        &path,
        lo,
        hi,
        k_linear,
        eye_on_axis,
        CATALOGUE_STIFFNESS,
        eye2,
    )?;
    println!("\nshoulder torque against angle (elbow at -1.2 rad): {path}");
    Ok(())
}

/// The shoulder torque against its angle without a spring and with each design.
fn draw(
    path: &str,
    lo: f64,
    hi: f64,
    k_linear: f64,
    eye_linear: [f64; 2],
    k2: f64,
    eye2: [f64; 2],
) -> Result<(), Box<dyn std::error::Error>> {
    if let Some(dir) = std::path::Path::new(path).parent() {
        if !dir.as_os_str().is_empty() {
            std::fs::create_dir_all(dir)?;
        }
    }
    let angles: Vec<f64> = (0..=200)
        .map(|i| lo + (hi - lo) * i as f64 / 200.0)
        .collect();
    let curve = |k: f64, eye: [f64; 2], l0: f64| -> Vec<(f64, f64)> {
        angles
            .iter()
            .map(|&q2| (q2, shoulder_torque(k, eye, l0, &pose(q2, ELBOWS[1]))))
            .collect()
    };
    let bare = curve(0.0, eye_linear, 0.0);
    let linear = curve(k_linear, eye_linear, 0.0);
    let nonlinear = curve(k2, eye2, FREE_LENGTH);
    let top = bare.iter().map(|p| p.1.abs()).fold(1.0, f64::max) * 1.1;

    let root = SVGBackend::new(path, (800, 500)).into_drawing_area();
    root.fill(&WHITE)?;
    let mut chart = ChartBuilder::on(&root)
        .caption(
            "Franka Panda shoulder torque, elbow at -1.2 rad",
            ("sans-serif", 22),
        )
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(lo..hi, -top..top)?;
    chart
        .configure_mesh()
        .x_desc("shoulder angle q2 (rad)")
        .y_desc("holding torque on joint 2 (N·m)")
        .draw()?;
    let series = [
        (bare, BLACK, "no spring".to_string()),
        (
            linear,
            BLUE,
            format!("zero-length spring, k = {k_linear:.0} N/m"),
        ),
        (
            nonlinear,
            RED,
            format!("5 cm spring, k = {k2:.0} N/m, eye fitted"),
        ),
    ];
    for (points, colour, label) in series {
        chart
            .draw_series(LineSeries::new(points, colour.stroke_width(2)))?
            .label(label)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], colour));
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()?;
    root.present()?;
    Ok(())
}
